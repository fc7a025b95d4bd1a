// The two plots of the selected DOF (uPlot, a small and fast chart library): the RBFs
// each in its own colour and their sum; the DOF's original and edited curves.
/* global uPlot */
import { cycleTimes, featureCurve } from './fk.js';

export const RBF_COLOURS = ['#e6850e', '#2a9d4b', '#8e44ad'];
const FINE = Array.from({ length: 201 }, (_, k) => k / 200);

function axes(yLabel) {
  const font = '13px sans-serif';
  return [
    { label: 'time in the gait cycle (0 to 1)', labelSize: 22, font, labelFont: font, size: 36 },
    { label: yLabel, labelSize: 22, font, labelFont: font, size: 52 },
  ];
}

export class DofPlots {
  constructor(rbfBox, curveBox, width) {
    const common = { width, height: 200, scales: { x: { time: false, range: [0, 1] } },
                     cursor: { drag: { x: false, y: false } }, legend: { live: false } };
    this.rbfPlot = new uPlot({
      ...common, axes: axes('added angle (deg)'),
      series: [{ label: 't' },
        ...RBF_COLOURS.map((c, k) => ({ label: `RBF ${k + 1}`, stroke: c, width: 2 })),
        { label: 'sum', stroke: '#111111', width: 2.5, dash: [7, 4] }],
    }, [FINE, [], [], [], []], rbfBox);
    this.curvePlot = new uPlot({
      ...common, axes: axes('angle (deg)'),
      series: [{ label: 't' }, { label: 'original', stroke: '#8a8f98', width: 2 },
        { label: 'edited', stroke: '#d62020', width: 2 }],
    }, [[0], [0], [0]], curveBox);
  }

  // slots: up to three {alpha, mu, sigma2} or null (unused); original: the DOF's values.
  show(slots, original) {
    const used = slots.filter(Boolean);
    const rbfLines = slots.map((r) => (r ? featureCurve([r], FINE) : FINE.map(() => null)));
    this.rbfPlot.setData([FINE, ...rbfLines, featureCurve(used, FINE)]);
    if (original) {
      const t = cycleTimes(original.length);
      const added = featureCurve(used, t);
      this.curvePlot.setData([t, original, original.map((v, f) => v + added[f])]);
    }
  }
}
