// Forward kinematics of a BVH skeleton and Gaussian RBF features, in the page.
//
// The same rules as motion_core.kinematics (Etemad 2014, Appendix A): per joint, the
// intrinsic Euler rotation of its channels in the joint's order (as scipy's upper-case
// orders), an optional fixed pre-rotation C (R -> C R C^T), a translation that is the rest
// offset with each axis that has a position channel replaced by it; world rotation and
// position composed down the chain. Plain doubles: the tests compare the page's joints
// with the library's to 1e-6.

function axisMatrix(axis, degrees) {
  const a = (degrees * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  if (axis === 'X') return [1, 0, 0, 0, c, -s, 0, s, c];
  if (axis === 'Y') return [c, 0, s, 0, 1, 0, -s, 0, c];
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

function mul(a, b) {
  const out = new Array(9);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    }
  }
  return out;
}

function apply(m, v) {
  return [m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]];
}

function transpose(m) { return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]; }

const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

// Joint positions (and end-site tips after them) for one frame of channel values.
export function framePositions(joints, row) {
  const worldR = [], worldP = [], tips = [];
  joints.forEach((jt, j) => {
    let r = IDENTITY;
    jt.rotation_columns.forEach((col, k) => {
      if (col >= 0) r = mul(r, axisMatrix(jt.order[k], row[col]));
    });
    if (jt.axes) {
      const c = [].concat(...jt.axes);
      r = mul(mul(c, r), transpose(c));
    }
    const t = jt.offset.slice();
    jt.position_columns.forEach((col, k) => { if (col >= 0) t[k] = row[col]; });
    if (jt.parent < 0) {
      worldR[j] = r;
      worldP[j] = t;
    } else {
      const pr = worldR[jt.parent], pp = worldP[jt.parent], d = apply(pr, t);
      worldR[j] = mul(pr, r);
      worldP[j] = [pp[0] + d[0], pp[1] + d[1], pp[2] + d[2]];
    }
  });
  joints.forEach((jt, j) => {
    if (jt.end_site) {
      const d = apply(worldR[j], jt.end_site);
      tips.push([worldP[j][0] + d[0], worldP[j][1] + d[1], worldP[j][2] + d[2]]);
    }
  });
  return { joints: worldP, tips };
}

// Eq. 7.1 in cycle-relative time: sum_j alpha_j exp(-(t - mu_j)^2 / (2 sigma_j^2)).
export function rbfValue(rbf, t) {
  return rbf.alpha * Math.exp(-((t - rbf.mu) ** 2) / (2 * rbf.sigma2));
}

export function featureCurve(rbfs, times) {
  return times.map((t) => rbfs.reduce((sum, r) => sum + rbfValue(r, t), 0));
}

// t = frame / n_frames, as motion_core.style.rbf.cycle_time.
export function cycleTimes(n) {
  return Array.from({ length: n }, (_, f) => f / n);
}
