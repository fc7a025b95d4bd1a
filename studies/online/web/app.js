/* The online session, from the browser check to the debriefing, in jsPsych, driven only by
 * the server's JSON (GET /api/study before consent; the plan POST /api/consent or
 * /api/resume answers after it). Every text from the server goes in as text or escaped
 * HTML (the consent pages come as HTML the server escaped); nothing is loaded from another
 * origin and no script is inline (CSP default-src 'self').
 *
 * Saving: each trial's row is put in a queue kept in localStorage, then posted; it leaves
 * the queue only when the server acknowledged it, and the queue is resent (with back-off,
 * and at once when the browser is online again) until it is empty, so a network cut or a
 * closed tab loses nothing. A reload resumes (the participant's token in localStorage, the
 * tab's id in sessionStorage) at the first trial neither confirmed by the server nor
 * waiting in the queue. The platform's completion redirect happens only after
 * POST /api/finish answered, which the server does only once it holds every trial.
 */
(function () {
  "use strict";

  const root = () => document.getElementById("study");
  const status = (text) => { document.getElementById("status").textContent = text || ""; };
  const PAGE = { ready: false, screen: "loading", shown: 0, trial_index: null, pending: 0, posted: 0, finished: false,
                 completion_url: null, error: null, attempt: null };
  const HISTORY = [], ERRORS = [];   // the screens shown and the server's refusals, for the tests and pilots
  window.affectlab = { state: () => ({ ...PAGE }), history: () => HISTORY.slice(), errors: () => ERRORS.slice() };
  /** The screen now on (its name for the tests; the history keeps each change). */
  function show(name) {
    PAGE.screen = name;
    if (HISTORY[HISTORY.length - 1] !== name) { HISTORY.push(name); PAGE.shown += 1; }
    if (HISTORY.length > 2000) HISTORY.shift();
  }

  // ---- text -------------------------------------------------------------------------
  const ESC = { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" };
  function esc(value) {
    return String(value === undefined || value === null ? "" : value).replace(/[&<>"']/g, (c) => ESC[c]);
  }
  /** Plain text as escaped paragraphs (a blank line separates them, a line break stays). */
  function paras(text) {
    return String(text || "").split(/\n\s*\n/).filter((p) => p.trim())
      .map((p) => `<p>${esc(p.trim()).replace(/\n/g, "<br>")}</p>`).join("");
  }
  function screen(name, html, klass) {
    return `<div class="affectlab-screen affectlab-${esc(name)} ${klass || ""}">${html}</div>`;
  }
  const T = {};      // the server's texts (study info, then the plan's)
  const t = (key, fallback) => (T[key] !== undefined && T[key] !== "" ? T[key] : fallback);

  function fail(message) {     // a screen that ends the page: one line, as text
    show("stopped");
    PAGE.error = message;
    root().innerHTML = screen("stopped", `<h1>${esc(t("stopped_title", "The study cannot go on"))}</h1>`);
    const p = document.createElement("p");
    p.textContent = message;
    root().firstChild.appendChild(p);
  }

  // ---- identity and storage -----------------------------------------------------------
  function platformIds() {
    const q = new URLSearchParams(NET.query());
    if (q.get("PROLIFIC_PID")) {
      return { platform: "prolific", platform_id: q.get("PROLIFIC_PID"), study_id: q.get("STUDY_ID") || undefined,
               session_id: q.get("SESSION_ID") || undefined };
    }
    if (q.get("id")) return { platform: "id", platform_id: q.get("id") };
    return null;
  }
  function randomId() {
    const bytes = new Uint8Array(16);
    crypto.getRandomValues(bytes);
    return Array.from(bytes, (b) => b.toString(16).padStart(2, "0")).join("");
  }
  function tabId() {
    let id = sessionStorage.getItem("affectlab:tab");
    if (!id) { id = randomId(); sessionStorage.setItem("affectlab:tab", id); }
    return id;
  }
  let KEY = "affectlab:";     // + the study's title and the platform id, set in main()
  const store = {
    get(name, fallback) {
      try { const v = JSON.parse(localStorage.getItem(KEY + name)); return v === null ? fallback : v; }
      catch (e) { return fallback; }
    },
    set(name, value) { localStorage.setItem(KEY + name, JSON.stringify(value)); },
    remove(name) { localStorage.removeItem(KEY + name); },
  };

  // ---- the server ---------------------------------------------------------------------
  class ApiError extends Error {
    constructor(status, message) { super(message); this.status = status; }
  }
  let TOKEN = null;
  async function api(method, path, body) {
    const headers = { "Content-Type": "application/json", "X-Affectlab-Tab": tabId() };
    if (TOKEN) headers["X-Affectlab-Participant-Token"] = TOKEN;
    let response;
    try {
      response = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body),
                                     cache: "no-store", credentials: "omit" });
    } catch (e) {
      throw new ApiError(0, t("offline", "The server cannot be reached (no network?)"));
    }
    let data = null;
    try { data = await response.json(); } catch (e) { data = null; }
    if (!response.ok) {
      ERRORS.push(`${response.status} ${method} ${path}: ${(data && data.error) || ""}`);
      throw new ApiError(response.status, (data && data.error) || `HTTP ${response.status} from ${path}`);
    }
    return data;
  }
  /** ``api`` retried while the network is down or the server is busy (5xx, 429); other
   * errors (a refusal) are thrown. */
  async function apiRetried(method, path, body) {
    for (let wait = 500; ; wait = Math.min(wait * 2, 8000)) {
      try {
        const out = await api(method, path, body);
        status("");
        return out;
      } catch (e) {
        if (e.status && e.status < 500 && e.status !== 429) throw e;
        status(`${e.message}: trying again…`);
        await new Promise((r) => setTimeout(r, wait));
      }
    }
  }

  // the transport (transport.js): this server's API, JATOS or a static site
  const NET = AffectlabTransport.create({ api, apiRetried, tabId, randomId, ApiError, store, status });

  // ---- the queue of rows --------------------------------------------------------------
  const queue = {
    items() { return store.get("queue", []); },
    indices() { return new Set(this.items().map((q) => q.trial_index)); },
    push(trial_index, row) {
      const items = this.items().filter((q) => q.trial_index !== trial_index);
      items.push({ trial_index, row });
      store.set("queue", items);      // durable before it is posted
      PAGE.pending = items.length;
      flush();
    },
    drop(trial_index) {
      const items = this.items().filter((q) => q.trial_index !== trial_index);
      store.set("queue", items);
      PAGE.pending = items.length;
    },
  };
  let flushing = null, retryTimer = null, backoff = 500, stopped = false;
  const emptied = [];          // resolvers waiting for an empty queue
  function flush() {
    if (flushing || stopped) return flushing;
    clearTimeout(retryTimer);
    flushing = (async () => {
      for (;;) {
        const items = queue.items();
        PAGE.pending = items.length;
        if (!items.length) {
          backoff = 500;
          status("");
          emptied.splice(0).forEach((resolve) => resolve());
          return;
        }
        const { trial_index, row } = items[0];
        try {
          await NET.trial(trial_index, row);
          queue.drop(trial_index);
          PAGE.posted += 1;
          backoff = 500;
        } catch (e) {
          if (e.status === 409 && /tab/i.test(e.message)) {       // a second live tab took over
            stopped = true;
            fail(e.message);
            return;
          }
          if (e.status && e.status < 500 && e.status !== 429) {   // refused: resending cannot help
            queue.drop(trial_index);
            PAGE.error = e.message;
            status(e.message);
            continue;
          }
          status(t("saving_later", "Your answers are kept in this browser and sent when the server can be reached."));
          retryTimer = setTimeout(() => flush(), backoff);
          backoff = Math.min(backoff * 2, 8000);
          return;
        }
      }
    })().finally(() => { flushing = null; });
    return flushing;
  }
  window.addEventListener("online", () => { backoff = 500; flush(); });
  function queueEmpty() {
    if (!queue.items().length) return Promise.resolve();
    const p = new Promise((resolve) => emptied.push(resolve));
    flush();
    return p;
  }

  // ---- keys on button screens (jsPsych's buttons take the mouse; the lab takes keys) ----
  let keyHandler = null;
  function onKeys(handler) {
    offKeys();
    // a key pressed before the screen was on (the Return that confirmed the trial before it, still
    // bubbling up to the document) is not for this screen: event times share performance.now()'s clock
    const since = performance.now();
    keyHandler = (ev) => { if (!ev.repeat && ev.timeStamp >= since && handler(ev)) ev.preventDefault(); };
    document.addEventListener("keydown", keyHandler);
  }
  function offKeys() {
    if (keyHandler) document.removeEventListener("keydown", keyHandler);
    keyHandler = null;
  }
  function clickOn(selector) {
    const el = root().querySelector(selector);
    if (el && !el.disabled) { el.click(); return true; }
    return false;
  }
  const isReturn = (ev) => ev.key === "Enter";
  const isSpace = (ev) => ev.key === " " || ev.code === "Space";

  /** A message screen: a title, paragraphs and one button; Space or Return goes on. */
  function message(name, title, text, button, extra) {
    return {
      type: jsPsychHtmlButtonResponse,
      stimulus: () => screen(name, `<h1>${esc(title)}</h1>${paras(typeof text === "function" ? text() : text)}${
        extra ? extra() : ""}`),
      choices: [button || t("continue", "Continue")],
      button_layout: "flex",
      button_html: (choice) => `<button class="jspsych-btn affectlab-primary">${esc(choice)}</button>`,
      on_load: () => {
        show(name);
        onKeys((ev) => (isSpace(ev) || isReturn(ev)) && clickOn("button"));
      },
      on_finish: offKeys,
    };
  }

  // ---- before consent -----------------------------------------------------------------
  /** The refresh rate from the median of 60 intervals between animation frames: jsPsych's
   * vsync_rate is their mean, which one late frame on a busy machine pulls below the display's
   * rate (a 60 Hz screen measured 45 Hz and refused); the median is the display's period. */
  function measureRefresh(frames) {
    return new Promise((resolve) => {
      const times = [];
      const tick = (t) => {
        times.push(t);
        if (times.length <= frames) requestAnimationFrame(tick);
        else {
          const d = times.slice(1).map((x, k) => x - times[k]).sort((a, b) => a - b);
          resolve(Math.round(100000 / d[Math.floor(d.length / 2)]) / 100);
        }
      };
      requestAnimationFrame(tick);
    });
  }

  function browserCheck(rules, result) {
    const measure = {
      type: jsPsychCallFunction,
      async: true,
      func: (done) => {
        show("browser-check");
        content().innerHTML = screen("browser-check", `<h1>${esc(t("checking_title", "Checking your browser"))}</h1>
          <p>${esc(t("checking_text", "Measuring the screen's refresh rate: please wait a moment."))}</p>`);
        measureRefresh(60).then((hz) => { result.refresh_hz = hz; done(); });
      },
    };
    const check = {
      type: jsPsychBrowserCheck,
      features: ["width", "height", "browser", "browser_version", "mobile", "os", "fullscreen"],
      minimum_width: rules.min_width || 0,
      minimum_height: rules.min_height || 0,
      window_resize_message: `<div class="affectlab-screen affectlab-browser-check"><h1>${
        esc(t("window_title", "Please make the window larger"))}</h1><p>${
        esc(t("window_text", "This study needs a larger browser window: maximise the window, or close other panels."))
      }</p><p class="affectlab-figures">${esc(t("window_needed", "needed"))}: <span id="browser-check-min-width"></span>
        × <span id="browser-check-min-height"></span> px; ${esc(t("window_now", "now"))}: <span
        id="browser-check-actual-width"></span> × <span id="browser-check-actual-height"></span> px</p></div>`,
      resize_fail_button_text: t("window_cannot", "I cannot make the window any larger"),
      inclusion_function: (data) => {
        data.vsync_rate = result.refresh_hz;
        PAGE.refusals = refusals(rules, data);
        return PAGE.refusals.length === 0;
      },
      exclusion_message: (data) => {
        // "I cannot make the window any larger" ends the check before inclusion_function runs
        if (!PAGE.refusals || !PAGE.refusals.length) PAGE.refusals = refusals(rules, { ...data, vsync_rate: result.refresh_hz });
        PAGE.refused = true;
        show("refused");
        return screen("refused", `<h1>${esc(t("refused_title", "This browser cannot run the study"))}</h1><ul>${
          (PAGE.refusals || []).map((r) => `<li>${esc(r)}</li>`).join("")}</ul><p>${
          esc(t("refused_text", "Nothing was recorded. You may close this tab."))}</p>`);
      },
      on_finish: (data) => {
        Object.assign(result, {
          width: window.innerWidth, height: window.innerHeight,
          device_pixel_ratio: window.devicePixelRatio || 1, user_agent: navigator.userAgent.slice(0, 400),
          touch: touchOnly(), mobile: !!data.mobile,
        });
      },
    };
    const fullscreen = {
      type: jsPsychFullscreen,
      css_classes: ["affectlab-left"],
      fullscreen_mode: true,
      delay_after: 0,
      message: () => screen("fullscreen", `<h1>${esc(t("ready_title", "Your browser is ready"))}</h1><p>${
        esc(t("ready_text", "The study runs in full screen. Please keep this window in full screen until the end."))
      }</p><p class="affectlab-figures">${esc(t("refresh", "refresh rate"))}: ${esc(Math.round(result.refresh_hz))} Hz;
        ${esc(t("window", "window"))}: ${esc(result.width)} × ${esc(result.height)} px</p>`),
      button_label: t("fullscreen_button", "Continue in full screen"),
      on_load: () => {
        show("fullscreen");
        onKeys((ev) => isReturn(ev) && clickOn("#jspsych-fullscreen-btn"));
      },
      on_finish: (data) => { offKeys(); PAGE.fullscreen = !!document.fullscreenElement || !!data.success; },
    };
    return [measure, check, fullscreen];
  }
  /** A phone or tablet: a coarse pointer and no fine one, or a mobile browser. */
  function touchOnly() {
    const coarse = matchMedia("(pointer: coarse)").matches, fine = matchMedia("(any-pointer: fine)").matches;
    return navigator.maxTouchPoints > 0 && coarse && !fine;
  }
  function refusals(rules, data) {
    const out = [];
    const hz = Number(data.vsync_rate);
    if (rules.min_refresh_hz && !(hz >= rules.min_refresh_hz)) {
      out.push(`${t("refresh_low", "The screen refreshes too slowly")}: ${Math.round(hz)} Hz (${
        t("at_least", "at least")} ${rules.min_refresh_hz} Hz)`);
    }
    if (rules.max_refresh_hz && hz > rules.max_refresh_hz) {
      out.push(`${t("refresh_high", "The screen's refresh rate is outside the study's range")}: ${Math.round(hz)} Hz`);
    }
    if ((data.width || 0) < (rules.min_width || 0) || (data.height || 0) < (rules.min_height || 0)) {
      out.push(`${t("window_small", "The window is too small")}: ${data.width} × ${data.height} px (${
        t("at_least", "at least")} ${rules.min_width} × ${rules.min_height} px)`);
    }
    if (!rules.allow_touch && (data.mobile || touchOnly())) {
      out.push(t("no_touch", "This study needs a computer with a keyboard: phones and tablets cannot take part."));
    }
    return out;
  }

  function consentPages(pages, decision) {
    let page = 0;
    const last = () => page === pages.length - 1;
    const node = {
      type: jsPsychHtmlButtonResponse,
      // the pages are HTML the server made, with every character of the form escaped
      stimulus: () => `<div class="affectlab-screen affectlab-consent"><div class="affectlab-consent-text">${
        pages[page]}</div><p class="affectlab-progress">${esc(t("page", "Page"))} ${page + 1} / ${pages.length}</p></div>`,
      choices: () => (last() ? [t("agree", "I agree"), t("disagree", "I do not agree")] : [t("next", "Next")])
        .concat(page > 0 ? [t("back", "Back")] : []),
      button_layout: "flex",
      button_html: (choice, k) => `<button class="jspsych-btn ${k === 0 ? "affectlab-primary" : ""}">${esc(choice)}</button>`,
      on_load: () => {
        show(last() ? "consent-last" : "consent");
        PAGE.consent_page = page + 1;
        onKeys(() => false);
      },
      on_finish: (data) => {
        offKeys();
        const labels = (last() ? ["agree", "disagree"] : ["next"]).concat(page > 0 ? ["back"] : []);
        const chosen = labels[data.response];
        if (chosen === "next") page += 1;
        else if (chosen === "back") page -= 1;
        else decision.agreed = chosen === "agree";
      },
    };
    return { timeline: [node], loop_function: () => decision.agreed === undefined };
  }

  function fieldsForm(fields, result) {
    const html = fields.map((f) => {
      const id = `field-${esc(f.name)}`, req = f.required ? " required" : "";
      const label = `<label for="${id}">${esc(f.label)}</label>`;
      if (f.type === "choice") {
        return `<fieldset class="affectlab-field"><legend>${esc(f.label)}</legend>${f.choices.map((c, k) =>
          `<label class="affectlab-option"><input type="radio" name="${esc(f.name)}" value="${esc(c)}"${
            k === 0 ? req : ""}> <span class="affectlab-key">${k + 1}</span> ${esc(c)}</label>`).join("")}</fieldset>`;
      }
      if (f.type === "number") {
        return `<div class="affectlab-field">${label}<input id="${id}" name="${esc(f.name)}" type="number" inputmode="numeric"
          step="1" min="${esc(f.min)}" max="${esc(f.max)}"${req}></div>`;
      }
      return `<div class="affectlab-field">${label}<input id="${id}" name="${esc(f.name)}" type="text"
        maxlength="${esc(f.max_length || 200)}" autocomplete="off"${req}></div>`;
    }).join("");
    return {
      type: jsPsychSurveyHtmlForm,
      css_classes: ["affectlab-left"],
      preamble: `<h1>${esc(t("fields_title", "About you"))}</h1><p>${
        esc(t("fields_text", "Your platform id is your contact: we do not ask for your name."))}</p>`,
      html: `<div class="affectlab-screen affectlab-fields">${html}</div>`,
      button_label: t("continue", "Continue"),
      autofocus: "",
      on_load: () => {
        show("fields");
        onKeys((ev) => {        // number keys choose the gender while no text field has the focus
          const a = document.activeElement;
          if (a && (a.type === "number" || a.type === "text")) return false;
          const radios = root().querySelectorAll(".affectlab-field input[type=radio]");
          const k = Number(ev.key);
          if (Number.isInteger(k) && k >= 1 && k <= radios.length) { radios[k - 1].checked = true; return true; }
          return false;
        });
      },
      on_finish: (data) => {
        offKeys();
        for (const f of fields) {
          const v = data.response[f.name];
          if (v === undefined || v === "") continue;
          result[f.name] = f.type === "number" ? Number(v) : String(v);
        }
      },
    };
  }

  // ---- the session --------------------------------------------------------------------
  const POINTS = new Map();     // points path -> the decoded stimulus
  function preload(trials) {
    const paths = [...new Set(trials.filter((x) => x.kind === "stimulus").map((x) => x.stimulus.points))];
    return {
      type: jsPsychCallFunction,
      async: true,
      on_start: () => { show("loading"); },
      func: (done) => {
        const el = content();
        let loaded = 0;
        const show = () => {
          el.innerHTML = screen("loading", `<h1>${esc(t("loading_title", "Loading the animations"))}</h1>
            <p class="affectlab-figures">${loaded} / ${paths.length}</p>`);
        };
        show();
        (async () => {
          for (const path of paths) {
            if (!POINTS.has(path)) {
              const json = await NET.json(path);
              POINTS.set(path, AffectlabPlayer.decode(json));
            }
            loaded += 1;
            show();
          }
        })().then(() => { el.innerHTML = ""; done(); }, (e) => { fail(`${path_of(e)}${e.message}`); });
      },
    };
  }
  const path_of = (e) => (e && e.status ? `HTTP ${e.status}: ` : "");

  function stimulusScale(stim) {
    // fit the stimulus into the window, never larger than drawn in the lab, room for the question
    const w = window.innerWidth - 32, h = window.innerHeight - 220;
    return Math.max(0.25, Math.min(1, w / stim.width, h / stim.height));
  }

  function motionTrial(entry, plan, check) {
    return {
      type: jsPsychAffectlabMotion,
      stimulus: () => POINTS.get(entry.stimulus.points),
      question: entry.question,
      design: entry.design,
      refresh_hz: check.refresh_hz,
      scale: () => stimulusScale(POINTS.get(entry.stimulus.points)),
      progress: plan.progress ? entry.progress || "" : "",
      texts: T.your_answer ? { your_answer: T.your_answer } : {},
      on_start: () => { show("trial"); PAGE.trial_index = entry.trial_index; },
      on_finish: (data) => { queue.push(entry.trial_index, motionRow(data)); },
    };
  }
  const ROW_KEYS = ["response", "response_key", "response_source", "text_answer", "rt_s", "first_rt_s", "changes",
    "loops_seen", "onset_s", "frame_interval_mean_ms", "frame_interval_sd_ms", "repeated_frames", "dropped_frames",
    "fixation_shown_s", "iti_shown_s", "answers_from_s", "early_keys", "stimulus_shown_s", "timed_out"];
  function motionRow(data) {
    const row = {};
    for (const k of ROW_KEYS) if (data[k] !== undefined && data[k] !== null) row[k] = data[k];
    return row;
  }

  // ---- questionnaire items ----------------------------------------------------------------
  const ANSWERS = () => store.get("answers", {});
  function remember(item, response) {
    const a = ANSWERS();
    a[item.id] = String(response);
    store.set("answers", a);
  }
  function asked(item) {
    const cond = item.ask_if;
    if (!cond) return true;
    if (item.ask_if_met === true || item.ask_if_met === false) {
      if (!(cond.item in ANSWERS())) return item.ask_if_met;   // answered before a reload: the server knows
    }
    return cond.answer.map(String).includes(ANSWERS()[cond.item]);
  }
  function media(path) {
    if (!path) return "";
    const url = esc(NET.file(path));
    return /\.(png|jpe?g|bmp)$/i.test(path) ? `<img class="affectlab-media" src="${url}" alt="">`
      : `<video class="affectlab-media" src="${url}" autoplay loop muted playsinline></video>`;
  }
  function itemHead(entry) {
    const item = entry.item;
    return `${entry.progress ? `<p class="affectlab-progress">${esc(entry.progress)}</p>` : ""}${media(item.media)}`;
  }
  function keysHint(item) {
    return item.keys_hint ? `<p class="affectlab-hint">${esc(item.keys_hint)}</p>` : "";
  }

  /** The labelled points in words, as the lab's ItemScale.anchors(): "1 = low   7 = high". */
  function anchorsLine(s, mid) {
    const parts = [[s.min, s.low], [mid, s.middle], [s.max, s.high]].filter(([, text]) => text)
      .map(([v, text]) => `${v} = ${text}`);
    return parts.length ? `<p class="affectlab-anchors">${esc(parts.join("     "))}</p>` : "";
  }

  function itemTrial(entry) {
    const item = entry.item;
    const started = { at: 0, source: "mouse" };
    const common = {
      on_load: () => { show("item"); PAGE.trial_index = entry.trial_index; started.at = performance.now(); },
    };
    const post = (response, text) => {
      const row = { rt_s: Math.max(0, (performance.now() - started.at) / 1000), response_source: started.source };
      if (item.typed) row.text_answer = text; else row.response = response;
      if (!item.typed) remember(item, response);
      queue.push(entry.trial_index, row);
    };
    const question = `<p class="affectlab-item-question">${esc(item.question)}</p>`;
    let node;
    if (item.type === "choice" || item.type === "yes_no") {
      // the options as escaped text (jsPsych puts each into a value attribute too); the answer is
      // read from which radio is checked, never from that attribute
      const options = item.choices.map((c) => esc(c));
      let chosen = -1;
      node = {
        type: jsPsychSurveyMultiChoice,
        preamble: itemHead(entry),
        questions: [{ prompt: question + keysHint(item), options, required: true, name: "answer" }],
        button_label: t("confirm", "Confirm"),
        on_load: () => {
          common.on_load();
          const radios = [...root().querySelectorAll("input[type=radio]")];
          radios.forEach((r, k) => r.addEventListener("change", () => { chosen = k; }));
          onKeys((ev) => {
            const k = Number(ev.key);
            const yn = item.type === "yes_no" ? { y: 0, n: 1 }[ev.key.toLowerCase()] : undefined;
            if (yn !== undefined || (Number.isInteger(k) && k >= 1 && k <= radios.length)) {
              chosen = yn !== undefined ? yn : k - 1;
              radios[chosen].checked = true; started.source = "keyboard"; return true;
            }
            if (isReturn(ev)) return clickOn("#jspsych-survey-multi-choice-next");
            return false;
          });
          root().addEventListener("pointerdown", () => { started.source = "mouse"; }, { once: true });
        },
        on_finish: () => { post(item.choices[chosen]); },
      };
    } else if (item.scale && item.scale.max - item.scale.min <= 10) {
      const s = item.scale, values = [];
      for (let v = s.min; v <= s.max; v++) values.push(v);
      const mid = Math.floor((s.min + s.max) / 2);
      const labels = values.map((v) => `<span class="affectlab-scale-value">${v}</span>${
        v === s.min && s.low ? `<span class="affectlab-anchor">${esc(s.low)}</span>` : ""}${
        v === mid && s.middle ? `<span class="affectlab-anchor">${esc(s.middle)}</span>` : ""}${
        v === s.max && s.high ? `<span class="affectlab-anchor">${esc(s.high)}</span>` : ""}`);
      let likertChosen = -1;
      const keyOf = (v) => (s.min >= 0 && s.max <= 9 ? String(v) : s.min >= 1 && s.max === 10 ? String(v % 10) : null);
      node = {
        type: jsPsychSurveyLikert,
        preamble: itemHead(entry),
        questions: [{ prompt: question + anchorsLine(s, mid) + keysHint(item), labels, required: true, name: "answer" }],
        button_label: t("confirm", "Confirm"),
        scale_width: Math.min(720, window.innerWidth - 40),
        on_load: () => {
          common.on_load();
          const radios = () => root().querySelectorAll("input[type=radio]");
          radios().forEach((r, k) => r.addEventListener("change", () => { likertChosen = k; }));
          onKeys((ev) => {
            const k = values.findIndex((v) => keyOf(v) === ev.key);
            const r = radios(), cur = [...r].findIndex((x) => x.checked);
            if (k >= 0) { r[k].checked = true; likertChosen = k; started.source = "keyboard"; return true; }
            if (ev.key === "ArrowRight" || ev.key === "ArrowLeft") {
              const next = cur < 0 ? values.indexOf(mid) : Math.max(0, Math.min(r.length - 1, cur + (ev.key === "ArrowRight" ? 1 : -1)));
              r[next].checked = true; likertChosen = next; started.source = "keyboard"; return true;
            }
            if (isReturn(ev)) return clickOn("#jspsych-survey-likert-next");
            return false;
          });
          root().addEventListener("pointerdown", () => { started.source = "mouse"; }, { once: true });
        },
        on_finish: () => { post(values[likertChosen]); },
      };
    } else if (item.scale) {         // a wide scale: a slider (mouse, or the arrow keys)
      const s = item.scale;
      const anchors = [s.low, s.middle, s.high].filter((x, k) => x || k !== 1).map((x) => esc(x || ""));
      node = {
        type: jsPsychHtmlSliderResponse,
        stimulus: itemHead(entry) + question + keysHint(item),
        labels: anchors,
        min: s.min, max: s.max, step: 1, slider_start: Math.floor((s.min + s.max) / 2),
        require_movement: true,
        button_label: t("confirm", "Confirm"),
        prompt: `<p class="affectlab-answer" id="affectlab-slider-value"></p>`,
        on_load: () => {
          common.on_load();
          const slider = root().querySelector("input[type=range]"), out = root().querySelector("#affectlab-slider-value");
          const show = () => { out.textContent = t("your_answer", "Your answer: {answer}").replace("{answer}", slider.value); };
          slider.addEventListener("input", show);
          slider.focus();                     // the arrow keys move it at once
          slider.addEventListener("keydown", () => { started.source = "keyboard"; });
          slider.addEventListener("pointerdown", () => { started.source = "mouse"; });
          onKeys((ev) => isReturn(ev) && clickOn("#jspsych-html-slider-response-next"));
        },
        on_finish: (data) => { offKeys(); post(Number(data.response)); },
      };
    } else if (item.type === "number") {
      node = {
        type: jsPsychSurveyHtmlForm,
        preamble: itemHead(entry),
        html: `${question}<input class="affectlab-number" name="answer" type="number" inputmode="decimal" required
          min="${esc(item.min)}" max="${esc(item.max)}" step="${item.integer ? 1 : "any"}">${keysHint(item)}`,
        button_label: t("confirm", "Confirm"),
        autofocus: "",
        on_load: () => { common.on_load(); started.source = "keyboard"; root().querySelector("input[name=answer]").focus(); },
        on_finish: (data) => { post(Number(data.response.answer)); },
      };
    } else {                         // text, free_text
      node = {
        type: jsPsychSurveyText,
        preamble: itemHead(entry),
        questions: [{ prompt: question + keysHint(item), rows: item.type === "free_text" ? 5 : 1, columns: 48,
                      required: !!item.required, name: "answer" }],
        button_label: t("confirm", "Confirm"),
        on_load: () => {
          common.on_load();
          started.source = "keyboard";
          const input = root().querySelector("input[type=text], textarea");
          input.maxLength = item.max_length || 200;
          input.focus();
        },
        on_finish: (data) => { post(null, String(data.response.answer || "")); },
      };
    }
    const nodes = [];
    if (item.description || item.example) {
      const ex = item.example || {};
      nodes.push(message("item-description", item.question, item.description,
                         t("continue", "Continue"), () => `${paras(ex.text)}${media(ex.media)}`));
    }
    node.css_classes = ["affectlab-left"];
    nodes.push(node);
    return { timeline: nodes, conditional_function: () => asked(item) };
  }

  // ---- the whole session from the plan ------------------------------------------------------
  function sessionTimeline(plan, check) {
    Object.assign(T, plan.texts || {});
    const done = new Set([...(plan.confirmed || []), ...queue.indices()]);
    const byIndex = new Map(plan.trials.map((x) => [x.trial_index, x]));
    const left = plan.trials.filter((x) => !done.has(x.trial_index));
    const blocks = new Map((plan.blocks || []).map((b) => [b.name, b]));
    const timeline = [preload(left)];
    let current = null, sinceBreak = 0;
    for (const entry of left) {
      if (entry.block !== current) {
        const b = blocks.get(entry.block) || {};
        timeline.push(message("instructions", b.heading || b.name || "", b.instructions || "", t("begin", "Begin")));
        current = entry.block;
      }
      if (entry.kind === "item") { timeline.push(itemTrial(entry)); continue; }
      if (plan.break_every && sinceBreak && sinceBreak % plan.break_every === 0 && !entry.practice) {
        timeline.push(message("break", t("break_title", "A short break"), t("break_text", ""), t("continue", "Continue")));
      }
      timeline.push(motionTrial(entry, plan, check));
      sinceBreak += entry.practice ? 0 : 1;
      const next = byIndex.get(entry.trial_index + 1);
      if (entry.practice && (!next || !next.practice)) {
        timeline.push(message("practice-end", t("practice_end_title", "Practice done"), t("practice_end_text", ""),
                              t("begin", "Begin")));
      }
    }
    timeline.push({
      type: jsPsychCallFunction,
      async: true,
      on_start: () => { show("saving"); },
      func: (finished) => {
        const el = content();
        el.innerHTML = screen("saving", `<h1>${esc(t("saving_title", "Saving your answers"))}</h1><p>${
          esc(t("saving_text", "Please keep this page open until your answers are saved."))}</p>`);
        queueEmpty().then(() => NET.finish()).then((out) => {
          PAGE.finished = true;
          PAGE.completion_url = out.completion_url || null;
          store.remove("queue");
          el.innerHTML = "";
          finished();
        }, (e) => fail(e.message));
      },
    });
    timeline.push(message("debriefing", t("debriefing_title", "Thank you"), t("debriefing_text", ""), t("continue", "Continue")));
    timeline.push(message("end", t("end_title", "The session is complete"), PAGE_END_TEXT,
                          t("done", "Done")));
    return timeline;
  }
  const PAGE_END_TEXT = () => (NET.platform === "static"
    ? t("end_text_static", "Your answers are kept in this browser: press Done, then download them on the next screen.")
    : PAGE.completion_url
    ? t("end_text_prolific", "Your answers are saved. The button below takes you back to Prolific to complete your submission.")
    : t("end_text_online", "Your answers are saved. You may close this tab now."));

  let JSP = null;
  /** Where the running trial draws (jsPsych's content element inside the display). */
  const content = () => (JSP ? JSP.getDisplayElement() : root());
  async function runTimeline(timeline) {
    root().replaceChildren();       // the loading line, or the last run's screen and wrapper
    const jsPsych = initJsPsych({ display_element: root(), show_progress_bar: false,
                                  on_trial_finish: () => { show("wait"); offKeys(); } });
    JSP = jsPsych;
    await jsPsych.run(timeline);
    return jsPsych;
  }

  // ---- main ---------------------------------------------------------------------------
  async function main() {
    let info;
    try { info = await NET.study(); } catch (e) { fail(e.message); return; }
    const ids = platformIds();
    Object.assign(T, info.texts || {});
    if (info.title) document.title = info.title;
    if (!ids) { fail(t("no_id", "This link has no participant id (PROLIFIC_PID or id): please use the link you were given.")); return; }
    KEY = `affectlab:${info.title || ""}:${ids.platform_id}:`;
    tabId();
    PAGE.ready = true;
    const check = {};
    let plan = null;
    const stored = store.get("session", null);
    if (stored && stored.token) {
      TOKEN = stored.token;
      try {
        const out = await NET.resume();
        plan = out.plan;
        if (out.token && out.token !== TOKEN) {      // a server may issue a new token with each attempt
          TOKEN = out.token;
          store.set("session", { ...stored, token: out.token });
        }
      } catch (e) {
        if (e.status === 409) { fail(e.message); return; }
        TOKEN = null;                 // the server does not know this token: start again from consent
        store.remove("session");
      }
    }
    if (plan) {
      PAGE.resumed = true;
      await runTimeline([...browserCheck(info.browser_rules || {}, check),
                         message("resume", t("resume_title", "Welcome back"), t("resume_text",
                           "You continue where you stopped; your earlier answers are kept."), t("continue", "Continue"))]);
      if (PAGE.refused) { show("refused"); return; }
    } else {
      const decision = {}, fields = {};
      await runTimeline([...browserCheck(info.browser_rules || {}, check),
                         consentPages(info.consent_pages || [], decision),
                         { timeline: [fieldsForm(info.fields || [], fields)], conditional_function: () => decision.agreed }]);
      if (PAGE.refused) { show("refused"); return; }
      if (!decision.agreed) {
        show("declined");
        root().innerHTML = screen("declined", `<h1>${esc(t("declined_title", "You did not agree to take part"))}</h1><p>${
          esc(t("declined_text", "Nothing was recorded. You may close this tab."))}</p>`);
        return;
      }
      let out;
      try {
        out = await NET.consent({ ...ids, agreed: true, fields, browser: check, tab: tabId() });
      } catch (e) { fail(e.message); return; }
      TOKEN = out.token;
      store.set("session", { token: out.token, participant_id: out.participant_id, session: out.session });
      plan = out.plan;
    }
    PAGE.attempt = plan.attempt;
    PAGE.participant_id = plan.participant_id;
    flush();                          // what an earlier run of this tab left unsent
    await runTimeline(sessionTimeline(plan, check));
    if (PAGE.screen === "stopped") return;
    if (PAGE.completion_url) {
      show("redirect");
      location.assign(PAGE.completion_url);
    } else {
      show("closed");
      root().innerHTML = screen("closed", `<h1>${esc(t("end_title", "The session is complete"))}</h1><p>${
        esc(t("close_tab", "You may close this tab now."))}</p>`);
      NET.end(root());                // JATOS: endStudy; a static site: its results file to download
    }
  }

  window.addEventListener("DOMContentLoaded", () => {
    main().catch((e) => fail(String(e && e.message ? e.message : e)));
  });
})();
