// The expert feature editor page (Etemad 2014, 7.4-7.5). Every value that comes from data
// (joint names, ids, messages) is put on the page as text (textContent), never as HTML.
import { cycleTimes, featureCurve, framePositions } from './fk.js';
import { DofPlots, RBF_COLOURS } from './plots.js';
import { FigureView } from './view3d.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const TOKEN_KEY = 'affectlab-editor-token';
const TOKEN = takeToken();
const SLOT_DEFAULTS = [0.25, 0.5, 0.75];
const HEARTBEAT_MS = 15000;

const S = {
  clip: null, view: null, plots: null, times: [],
  expert: null, session: null, step: null, stepSeconds: 0, stepClock: 0, stale: false,
  set: new Map(), undo: [],            // committed features: DOF -> [{alpha, mu, sigma2}]
  joint: -1, dof: null,
  slots: [null, null, null],           // the sliders: {on, alpha, mu, sigma} per slot
  preview: true, playing: true, t0: performance.now(), frame: 0,
  shown: new Map(),                    // DOF column -> per-frame offset, what is drawn
  stats: { frameTimes: [], latencies: [], pendingInput: null, pendingPointer: null },
};

// -- server ---------------------------------------------------------------------------
// The token never travels in a cookie (a browser sends the cookies of 127.0.0.1 to every
// server there, whatever its port). It comes in the address's fragment (never sent to a
// server), is kept in this tab's sessionStorage (readable by this origin, port included,
// only; it lets a reload work) and leaves the address bar at once.
function takeToken() {
  const fragment = new URLSearchParams(location.hash.slice(1));
  const given = fragment.get('token') || params.get('token');
  if (given) sessionStorage.setItem(TOKEN_KEY, given);
  params.delete('token');
  showAddress();
  return given || sessionStorage.getItem(TOKEN_KEY) || '';
}

function showAddress() {
  const query = params.toString();
  history.replaceState(null, '', location.pathname + (query ? `?${query}` : ''));
}

class ApiError extends Error {
  constructor(message, status) { super(message); this.status = status; }
}

async function api(method, path, body) {
  const r = await fetch(path, { method, headers: { 'X-Affectlab-Token': TOKEN, 'Content-Type': 'application/json' },
                                body: body === undefined ? undefined : JSON.stringify(body) });
  const data = await r.json().catch(() => null);
  if (data === null && r.status === 403) {  // the token gate's answer (not JSON)
    throw new ApiError('this page does not hold the running editor\'s token: open the address the editor printed', 403);
  }
  if (!r.ok || data === null) throw new ApiError((data && data.error) || `HTTP ${r.status}`, r.status);
  return data;
}

// Saves go one after the other, each with the revision the one before returned (two at
// once would carry the same revision and the second be refused as stale).
let saving = Promise.resolve();
function oneAtATime(action) {
  const run = saving.then(action);
  saving = run.catch(() => {});
  return run;
}

// Another tab or window saved this expert's session since this page did: the server kept
// that work and refused ours (409). Nothing more is sent from this page until it reloads.
function showStale(message) {
  S.stale = true;
  clearTimeout(saveTimer);
  $('save').disabled = $('finish').disabled = $('apply').disabled = true;
  $('finish-confirm').hidden = true;
  $('stale-detail').textContent = message;
  $('stale').hidden = false;
  say('not saved: this page is behind another tab; reload it', true);
}

function say(text, isError = false) {
  const box = $('status');
  box.textContent = text;
  box.className = isError ? 'error' : '';
}

async function guarded(action) {
  try {
    return await action();
  } catch (err) {
    if (err.status === 409) showStale(err.message); else say(err.message, true);
    return null;
  }
}

// -- the feature set ------------------------------------------------------------------
function setJSON(set = S.set) {
  return { theme: S.step || '', metadata: {},
           features: [...set].map(([dof, rbfs]) => ({ dof, rbfs: rbfs.map((r) => ({ alpha: r.alpha, mu: r.mu, sigma2: r.sigma2 })) })) };
}

function setFrom(json) {
  return new Map(json.features.map((f) => [f.dof, f.rbfs.map((r) => ({ alpha: r.alpha, mu: r.mu, sigma2: r.sigma2 }))]));
}

function pendingRbfs() {
  return S.slots.filter((s) => s && s.on && s.alpha !== 0)
    .map((s) => ({ alpha: s.alpha, mu: s.mu, sigma2: s.sigma * s.sigma }));
}

// What is drawn: the committed set, with the selected axis's sliders in preview mode.
function shownSet() {
  const shown = new Map(S.set);
  if (S.preview && S.dof) {
    const pending = pendingRbfs();
    if (pending.length) shown.set(S.dof, pending); else shown.delete(S.dof);
  }
  return shown;
}

function refreshFigure() {
  const col = (dof) => S.clip.dof_names.indexOf(dof);
  S.shown = new Map([...shownSet()].map(([dof, rbfs]) => [col(dof), featureCurve(rbfs, S.times)]));
  scheduleVisibility();
}

function rowFor(frame, shown = S.shown) {
  const row = S.clip.values[frame].slice();
  shown.forEach((curve, col) => { row[col] += curve[frame]; });
  return row;
}

// -- sliders --------------------------------------------------------------------------
function slider(k, name, label, min, max, step, unit) {
  const id = `rbf${k}-${name}`;
  const wrap = document.createElement('div');
  wrap.className = 'slider';
  const lab = document.createElement('label');
  lab.htmlFor = id;
  lab.textContent = label;
  const input = Object.assign(document.createElement('input'), { type: 'range', id, min, max, step });
  const out = document.createElement('output');
  out.id = `${id}-value`;
  // latency is timed from the pointer event (its platform time) that moved the slider, or
  // from the input event when a key moved it: the oldest such event not yet drawn
  input.addEventListener('pointermove', (e) => {
    if (e.buttons && S.stats.pendingPointer === null) S.stats.pendingPointer = e.timeStamp;
  });
  input.addEventListener('input', (e) => {
    if (S.stats.pendingInput === null) S.stats.pendingInput = Math.min(e.timeStamp, S.stats.pendingPointer ?? Infinity);
    S.slots[k][name] = parseFloat(input.value);
    out.textContent = `${input.value} ${unit}`;
    slotsChanged();
  });
  wrap.append(lab, input, out);
  return wrap;
}

function buildSlots() {
  const box = $('slots');
  for (let k = 0; k < 3; k++) {
    const card = document.createElement('div');
    card.className = 'slot';
    card.style.borderTopColor = RBF_COLOURS[k];
    const on = Object.assign(document.createElement('input'), { type: 'checkbox', id: `rbf${k}-on` });
    const title = document.createElement('label');
    title.htmlFor = on.id;
    title.textContent = ` RBF ${k + 1}`;
    title.style.color = RBF_COLOURS[k];
    on.addEventListener('change', () => { S.slots[k].on = on.checked; slotsChanged(); });
    const head = document.createElement('div');
    head.className = 'slot-head';
    head.append(on, title);
    card.append(head, slider(k, 'alpha', 'amplitude', -40, 40, 0.1, 'deg'),
                slider(k, 'mu', 'centre', 0, 1, 0.005, 'of the cycle'),
                slider(k, 'sigma', 'width σ', 0.02, 0.6, 0.005, 'of the cycle'));
    box.append(card);
  }
}

function showSlots() {
  S.slots.forEach((s, k) => {
    $(`rbf${k}-on`).checked = s.on;
    for (const name of ['alpha', 'mu', 'sigma']) {
      $(`rbf${k}-${name}`).value = s[name];
      $(`rbf${k}-${name}-value`).textContent = $(`rbf${k}-${name}`).value
        + (name === 'alpha' ? ' deg' : ' of the cycle');
    }
  });
  const disabled = !S.dof;
  document.querySelectorAll('#slots input').forEach((el) => { el.disabled = disabled; });
}

function slotsFromSet(dof) {
  const rbfs = S.set.get(dof) || [];
  S.slots = [0, 1, 2].map((k) => (rbfs[k]
    ? { on: true, alpha: rbfs[k].alpha, mu: rbfs[k].mu, sigma: Math.sqrt(rbfs[k].sigma2) }
    : { on: false, alpha: 0, mu: SLOT_DEFAULTS[k], sigma: 0.1 }));
  showSlots();
}

function slotsChanged() {
  if (S.plots) S.plots.show(S.slots.map((s) => (s.on ? { alpha: s.alpha, mu: s.mu, sigma2: s.sigma * s.sigma } : null)),
                S.dof ? S.clip.values.map((row) => row[S.clip.dof_names.indexOf(S.dof)]) : null);
  if (S.preview) refreshFigure();
  $('apply').disabled = !S.dof;
}

// -- joints and axes ------------------------------------------------------------------
function jointTitle(jt) {
  return jt.semantic ? `${jt.name} (${jt.semantic.replace('_', ' ')})` : jt.name;
}

function buildJointList() {
  const list = $('joint-select');
  S.clip.joints.forEach((jt, j) => {
    if (!jt.planes.length) return;
    const opt = document.createElement('option');
    opt.value = String(j);
    opt.textContent = jointTitle(jt);
    list.append(opt);
  });
  list.addEventListener('change', () => selectJoint(parseInt(list.value, 10)));
}

function selectJoint(j) {
  const jt = S.clip.joints[j];
  if (!jt || !jt.planes.length) return;
  S.joint = j;
  S.view.select(j);
  $('joint-select').value = String(j);
  const box = $('axis-options');
  box.replaceChildren();
  let first = null;
  const taken = new Set();
  jt.planes.forEach((p) => {
    const row = document.createElement('label');
    const radio = Object.assign(document.createElement('input'), { type: 'radio', name: 'axis', value: p.dof });
    radio.dataset.plane = p.plane;
    const text = document.createElement('span');
    const channel = p.dof.split('.').pop();
    if (taken.has(p.dof)) {
      radio.disabled = true;
      text.textContent = ` ${p.label}: no channel of its own at this pose (${channel} is ${p.shared_with.join(', ')})`;
    } else {
      text.textContent = ` ${p.label} `;
      const small = document.createElement('small');
      small.textContent = channel;
      text.append(small);
      if (first === null || S.set.has(p.dof) && !S.set.has(first)) first = p.dof;
    }
    taken.add(p.dof);
    radio.addEventListener('change', () => selectDof(p.dof));
    row.append(radio, text);
    box.append(row);
  });
  selectDof(first);
}

function selectDof(dof) {
  if (S.dof && S.dof !== dof && JSON.stringify(pendingRbfs()) !== JSON.stringify(S.set.get(S.dof) || [])) {
    say(`unapplied changes to ${S.dof} were dropped`);
  }
  S.dof = dof;
  document.querySelectorAll('#axis-options input').forEach((r) => { r.checked = r.value === dof; });
  slotsFromSet(dof);
  slotsChanged();
  $('clear-dof').disabled = !S.set.has(dof);
}

function planeOf(dof) {
  for (const jt of S.clip.joints) {
    const p = jt.planes.find((q) => q.dof === dof);
    if (p) return `${jt.name}: ${p.label.split(' ')[0]}`;
  }
  return dof;
}

function showEdited() {
  const list = $('edited-list');
  list.replaceChildren();
  S.set.forEach((rbfs, dof) => {
    const li = document.createElement('li');
    const b = Object.assign(document.createElement('button'), { type: 'button' });
    b.textContent = `${planeOf(dof)} (${rbfs.length} RBF${rbfs.length > 1 ? 's' : ''})`;
    b.addEventListener('click', () => {
      const j = S.clip.joints.findIndex((jt) => jt.planes.some((p) => p.dof === dof));
      selectJoint(j);
      selectDof(dof);
    });
    li.append(b);
    list.append(li);
  });
  if (!S.set.size) list.append(Object.assign(document.createElement('li'), { textContent: 'nothing yet' }));
  $('undo').disabled = !S.undo.length;
  $('clear-dof').disabled = !S.dof || !S.set.has(S.dof);
}

// -- edits ----------------------------------------------------------------------------
function commit(nextSet, message) {
  S.undo.push(JSON.stringify(setJSON()));
  S.set = nextSet;
  afterEdit(message);
}

function afterEdit(message) {
  if (S.dof) slotsFromSet(S.dof);
  slotsChanged();
  refreshFigure();
  showEdited();
  autosave();
  say(message);
}

function applyDof() {
  if (!S.dof) return;
  const next = new Map(S.set);
  const pending = pendingRbfs();
  if (pending.length) next.set(S.dof, pending); else next.delete(S.dof);
  commit(next, `applied ${pending.length} RBF${pending.length === 1 ? '' : 's'} to ${planeOf(S.dof)}`);
}

function undo() {
  if (!S.undo.length) return;
  S.set = setFrom(JSON.parse(S.undo.pop()));
  afterEdit('undone');
}

let saveTimer = null;
function autosave() {
  clearTimeout(saveTimer);
  saveTimer = setTimeout(() => guarded(save), 400);
}

function save() {
  clearTimeout(saveTimer);
  return oneAtATime(async () => {
    if (!S.step || S.stale) return;
    const view = await api('POST', `/api/session/${S.expert}/save`,
                           { step: S.step, set: setJSON(), revision: S.session.revision });
    showSession(view, false);
    say(`saved ${S.step} (${S.set.size} axes edited) at ${new Date().toLocaleTimeString()}`);
  });
}

async function loadSaved() {
  const which = $('load-which').value;
  if (!which) return;
  const json = await api('GET', `/api/session/${S.expert}/sets/${which}`);
  commit(setFrom(json), `loaded your ${which} set (${json.features.length} axes)`);
}

async function importFile(file) {
  let json;
  try { json = JSON.parse(await file.text()); } catch (err) { throw new Error(`${file.name}: not JSON (${err.message})`); }
  const checked = await api('POST', '/api/validate', { set: json });
  commit(setFrom(checked.set), `imported ${file.name} (${checked.set.features.length} axes)`);
}

// -- visibility -----------------------------------------------------------------------
let visTimer = null;
function scheduleVisibility() {
  clearTimeout(visTimer);
  visTimer = setTimeout(() => guarded(showVisibility), 300);
}

async function showVisibility() {
  const v = await api('POST', '/api/visibility', { set: setJSON(shownSet()) });
  const d = S.clip.display;
  const cm = (x) => (x === null ? '' : `${x.toFixed(2)} cm, `);
  const box = $('visibility');
  box.replaceChildren();
  const head = document.createElement('b');
  head.textContent = `How visible (markers, at w = 1, ${d.width} × ${d.height} px display): `;
  const body = document.createElement('span');
  body.textContent = `mean ${cm(v.mean_cm)}${v.mean_pct_height.toFixed(2)}% of height, ${v.mean_px.toFixed(1)} px; `
    + `largest ${cm(v.max_cm)}${v.max_pct_height.toFixed(2)}% of height, ${v.max_px.toFixed(1)} px.`;
  box.append(head, body);
  box.dataset.meanPx = v.mean_px;
  box.dataset.maxPx = v.max_px;
  if (S.set.size && v.max_px < 2) {
    box.append(Object.assign(document.createElement('p'), { className: 'warn',
      textContent: 'Under two pixels at the study\'s size: viewers may not see this change.' }));
  }
}

// -- sessions -------------------------------------------------------------------------
const STEP_TEXT = (step, session) => {
  if (step === 'practice') return 'Practice (not analysed): make the walker look down and swing the arms more';
  const k = session.order.indexOf(step) + 1;
  return `Theme ${k} of 6: make the walk look ${step.toUpperCase()}`;
};

function showSession(view, reset) {
  S.session = view.session;
  const step = S.session.current;
  if (step === null) {
    S.step = null;
    ['editor-screen', 'start-screen'].forEach((id) => { $(id).hidden = true; });
    $('done-screen').hidden = false;
    $('save').disabled = $('finish').disabled = true;
    $('step-banner').textContent = 'all themes finished';
    return;
  }
  if (reset || step !== S.step) {
    S.step = step;
    S.set = view.current_set ? setFrom(view.current_set) : new Map();
    S.undo = [];
    S.view.select(-1);
    S.joint = -1;
    S.dof = null;
    $('axis-options').replaceChildren();
    slotsFromSet(null);
    afterEditQuiet();
  }
  S.stepSeconds = S.session.steps[step].seconds;
  S.stepClock = performance.now();
  $('step-banner').textContent = STEP_TEXT(step, S.session);
  $('finish').textContent = step === 'practice' ? 'Finish practice' : 'Finish theme';
  $('save').disabled = $('finish').disabled = false;
  const load = $('load-which');
  load.replaceChildren();
  view.saved.forEach((s) => {
    load.append(Object.assign(document.createElement('option'), { value: s.step, textContent: `${s.step} (${s.status})` }));
  });
}

function afterEditQuiet() {
  slotsChanged();
  refreshFigure();
  showEdited();
}

async function start(expert) {
  const view = await api('POST', '/api/session', { expert });
  S.expert = expert;
  params.set('expert', expert);   // a reload (after a stale save, say) comes back to this session
  showAddress();
  $('expert-label').textContent = `expert ${expert}`;
  $('start-screen').hidden = true;
  $('editor-screen').hidden = false;
  if (!S.plots) S.view.frame(framePositions(S.clip.joints, S.clip.values[0]));  // once the canvas has its size
  if (!S.plots) S.plots = new DofPlots($('rbf-plot'), $('curve-plot'), Math.floor(($('plots').clientWidth - 10) / 2));
  showSession(view, true);
  if (S.session.current === 'practice' && !view.saved.length) $('instructions').hidden = false;
}

function askFinish() {
  $('finish-question').textContent = `Finish ${S.step === 'practice' ? 'the practice' : `the theme ${S.step}`} with `
    + `${S.set.size} edited axes? The set is saved and the editor starts afresh.`;
  $('finish-confirm').hidden = false;
}

function finish() {
  $('finish-confirm').hidden = true;
  clearTimeout(saveTimer);
  return oneAtATime(async () => {
    if (S.stale) return;
    const done = S.step;
    const view = await api('POST', `/api/session/${S.expert}/finish`,
                           { step: S.step, set: setJSON(), revision: S.session.revision });
    showSession(view, true);
    say(`finished ${done}; its set is saved`);
  });
}

// -- animation ------------------------------------------------------------------------
function loop(now) {
  if (S.playing) S.frame = Math.floor(((now - S.t0) / 1000) * S.clip.fps) % S.clip.n_frames;
  S.view.update(framePositions(S.clip.joints, rowFor(S.frame)));
  S.view.render();
  const st = S.stats;
  st.frameTimes.push(now);
  if (st.frameTimes.length > 2000) st.frameTimes.shift();
  if (st.pendingInput !== null) st.latencies.push(performance.now() - st.pendingInput);
  st.pendingInput = st.pendingPointer = null;
  $('frame-label').textContent = `frame ${S.frame + 1} of ${S.clip.n_frames} (${S.clip.fps.toFixed(0)} fps)`;
  if (S.step) {
    const s = Math.floor(S.stepSeconds + (performance.now() - S.stepClock) / 1000);
    $('timer').textContent = `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')} on this step`;
  }
  requestAnimationFrame(loop);
}

// Read-only hooks for the tests and the benchmark (they never act for the user).
window.affectlab = {
  ready: false,
  state: () => ({ expert: S.expert, step: S.step, joint: S.joint >= 0 ? S.clip.joints[S.joint].name : null,
                  dof: S.dof, set: setJSON(), undo: S.undo.length, session: S.session, stale: S.stale }),
  jointScreen: (name) => S.view.screenPosition(S.clip.joints.findIndex((jt) => jt.name === name)),
  committedPositions: () => {
    const committed = new Map([...S.set].map(([dof, rbfs]) => [S.clip.dof_names.indexOf(dof), featureCurve(rbfs, S.times)]));
    return S.clip.values.map((_, f) => framePositions(S.clip.joints, rowFor(f, committed)).joints);
  },
  stats: () => ({ frameTimes: S.stats.frameTimes.slice(), latencies: S.stats.latencies.slice() }),
  resetStats: () => { S.stats.frameTimes = []; S.stats.latencies = []; },
};

async function main() {
  if (!TOKEN) { say('this address has no token: open the one the editor printed', true); return; }
  S.clip = await api('GET', '/api/clip');
  S.times = cycleTimes(S.clip.n_frames);
  S.view = new FigureView($('figure'), S.clip, selectJoint);
  buildSlots();
  buildJointList();
  slotsFromSet(null);
  afterEditQuiet();
  $('apply').addEventListener('click', applyDof);
  $('undo').addEventListener('click', undo);
  $('clear-dof').addEventListener('click', () => {
    const next = new Map(S.set);
    next.delete(S.dof);
    commit(next, `removed the curves of ${planeOf(S.dof)}`);
  });
  $('save').addEventListener('click', () => guarded(save));
  $('load').addEventListener('click', () => guarded(loadSaved));
  $('import-file').addEventListener('change', (e) => { if (e.target.files[0]) guarded(() => importFile(e.target.files[0])); });
  $('finish').addEventListener('click', askFinish);
  $('finish-yes').addEventListener('click', () => guarded(finish));
  $('finish-no').addEventListener('click', () => { $('finish-confirm').hidden = true; });
  $('stale-reload').addEventListener('click', () => location.reload());
  $('show-instructions').addEventListener('click', () => { $('instructions').hidden = false; });
  $('close-instructions').addEventListener('click', () => { $('instructions').hidden = true; });
  $('play').addEventListener('click', () => {
    S.playing = !S.playing;
    $('play').textContent = S.playing ? 'Pause' : 'Play';
    S.t0 = performance.now() - (S.frame / S.clip.fps) * 1000;
  });
  $('preview').addEventListener('change', (e) => { S.preview = e.target.checked; refreshFigure(); });
  $('start-form').addEventListener('submit', (e) => { e.preventDefault(); guarded(() => start($('expert-id').value.trim())); });
  setInterval(() => {
    if (S.step && !S.stale && document.visibilityState === 'visible') {
      guarded(() => api('POST', `/api/session/${S.expert}/heartbeat`, { step: S.step }));
    }
  }, HEARTBEAT_MS);
  requestAnimationFrame(loop);
  const config = await api('GET', '/api/config');
  const expert = params.get('expert') || config.expert;
  if (expert) await guarded(() => start(expert));
  window.affectlab.ready = true;
}

main().catch((err) => say(err.message, true));
