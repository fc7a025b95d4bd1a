/*
 * jsPsychAffectlabMotion: one stimulus trial of an affectlab study in the browser, as the
 * lab's trial runs it (studies/session/trial.py, studies/session/design.py), on jsPsych 8.
 *
 * The trial: a blank inter-trial interval, the fixation mark, then the stimulus drawn live
 * on a <canvas> from its points file (stimuli/web/motion-player.js), looping, with the
 * question, the answer labels, a slider (ratings), the current answer and the key hints,
 * until an answer is confirmed with Return or the deadline passes.
 *
 * Timing, as the lab's: every screen change is a requestAnimationFrame callback; the onset
 * is the timestamp of the callback that drew the first stimulus frame. Each callback's
 * refresh (counted from the onset: the callbacks, and the refreshes the timestamps show
 * were missed) chooses the frame: floor(refresh * fps / refresh_hz) mod n_frames, with
 * refresh_hz the rate the browser check measured; never the wall clock. Intervals between
 * callbacks over 1.5 refresh periods are dropped frames; a stimulus frame shown on more
 * refreshes than planned is a repeated frame (the lab's FrameLog). Key times are those of
 * jsPsych's keyboard listener (performance.now() when the key event arrived); keys before
 * the onset are not answers, keys before the minimum viewing time are counted
 * (early_keys) and ignored; a trial not confirmed by its deadline is timed out (response
 * null); after its maximum presentation the stimulus is replaced by its background.
 *
 * The data: the answer and timing columns of the lab's session file (times in seconds,
 * onset_s on performance.now()'s clock), null where the lab writes n/a, and frames_drawn.
 */
var jsPsychAffectlabMotion = (function (jspsych) {
  "use strict";

  var DROPPED_FRAME = 1.5;   // an interval over 1.5 refresh periods counts as a dropped frame (as the lab)
  var GRID_SLACK = 0.2;      // refreshes a timestamp may seem early of its refresh (studies/session/timing.py)

  var info = {
    name: "affectlab-motion",
    version: "1.0.0",
    parameters: {
      /** The decoded points object (AffectlabPlayer.decode) or the points file's URL. */
      stimulus: {type: jspsych.ParameterType.OBJECT, default: undefined},
      /** The plan's question: {type: "choice", text, choices: [{key, label}]} or
       * {type: "rating", text, low, high, low_label, high_label}. */
      question: {type: jspsych.ParameterType.OBJECT, default: undefined},
      /** The plan's design: {iti_s, fixation_s, fixation: {shape, size, colour}, min_view_s,
       * min_view_loops, deadline_s, max_presentation_s, repeat_timed_out}. */
      design: {type: jspsych.ParameterType.OBJECT, default: {}},
      /** The display's refresh rate measured by the browser check, Hz. */
      refresh_hz: {type: jspsych.ParameterType.FLOAT, default: 60},
      /** CSS pixels per stimulus pixel. */
      scale: {type: jspsych.ParameterType.FLOAT, default: 1},
      /** The progress line above the stimulus. */
      progress: {type: jspsych.ParameterType.STRING, default: ""},
      /** Texts that replace the lab's defaults: {choose, rate_keys, rate_arrows, confirm, your_answer}
       * (your_answer with {answer} where the answer goes). */
      texts: {type: jspsych.ParameterType.OBJECT, default: {}}
    },
    data: {
      response: {type: jspsych.ParameterType.COMPLEX},
      response_key: {type: jspsych.ParameterType.STRING},
      response_source: {type: jspsych.ParameterType.STRING},
      text_answer: {type: jspsych.ParameterType.STRING},
      rt_s: {type: jspsych.ParameterType.FLOAT},
      first_rt_s: {type: jspsych.ParameterType.FLOAT},
      changes: {type: jspsych.ParameterType.INT},
      loops_seen: {type: jspsych.ParameterType.INT},
      onset_s: {type: jspsych.ParameterType.FLOAT},
      frame_interval_mean_ms: {type: jspsych.ParameterType.FLOAT},
      frame_interval_sd_ms: {type: jspsych.ParameterType.FLOAT},
      repeated_frames: {type: jspsych.ParameterType.INT},
      dropped_frames: {type: jspsych.ParameterType.INT},
      fixation_shown_s: {type: jspsych.ParameterType.FLOAT},
      iti_shown_s: {type: jspsych.ParameterType.FLOAT},
      answers_from_s: {type: jspsych.ParameterType.FLOAT},
      early_keys: {type: jspsych.ParameterType.INT},
      stimulus_shown_s: {type: jspsych.ParameterType.FLOAT},
      timed_out: {type: jspsych.ParameterType.BOOL},
      frames_drawn: {type: jspsych.ParameterType.INT}
    }
  };

  var DEFAULT_TEXTS = {
    choose: "Keys 1-{n}: choose", rate_keys: "Keys {low}-{high} or the mouse: rate",
    rate_arrows: "Left/Right arrows or the mouse: rate",
    confirm: "Return: confirm (you can change your answer first)",
    your_answer: "Your answer: {answer} (Return to confirm)"
  };

  function fill(text, values) {
    return String(text).replace(/\{(\w+)\}/g, function (m, k) { return k in values ? String(values[k]) : m; });
  }

  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;   // text only: never HTML from data
    return e;
  }

  function round(x, digits) {
    var f = Math.pow(10, digits);
    return Math.round(x * f) / f;
  }

  /** The lab's FrameLog: the refresh each callback landed on, the frame it showed. */
  function FrameLog(fps, hz) {
    this.fps = fps;
    this.hz = hz;
    this.onset = null;
    this.flips = [];
    this.grid = 0;
  }
  FrameLog.prototype.nextRefresh = function () {
    return this.flips.length ? this.flips[this.flips.length - 1][0] + 1 : 0;
  };
  FrameLog.prototype.refreshAt = function (t) {
    if (this.onset === null) return 0;
    var u = (t - this.onset) * this.hz / 1000;
    return Math.max(Math.floor(u - this.grid + GRID_SLACK), this.nextRefresh());
  };
  FrameLog.prototype.flipped = function (t, k, frame) {
    if (this.onset === null) this.onset = t;
    var u = (t - this.onset) * this.hz / 1000;
    this.grid = Math.min(this.grid, u - k);
    this.flips.push([k, frame]);
  };
  FrameLog.prototype.planned = function (k) {
    return Math.floor(k * this.fps / this.hz + 1e-9);
  };
  FrameLog.prototype.repeated = function () {
    if (!this.flips.length) return 0;
    var last = this.flips[this.flips.length - 1][0], shown = {}, planned = {}, i, n = 0;
    for (i = 0; i < this.flips.length; i++) {
      var next = i + 1 < this.flips.length ? this.flips[i + 1][0] : last + 1, f = this.flips[i][1];
      shown[f] = (shown[f] || 0) + next - this.flips[i][0];
    }
    for (i = 0; i <= last; i++) planned[this.planned(i)] = (planned[this.planned(i)] || 0) + 1;
    for (var key in shown) if (shown[key] > (planned[key] || 0)) n++;
    return n;
  };

  function meanSd(xs) {
    if (!xs.length) xs = [0];
    var m = xs.reduce(function (a, b) { return a + b; }, 0) / xs.length;
    var v = xs.reduce(function (a, b) { return a + (b - m) * (b - m); }, 0) / xs.length;
    return [m, Math.sqrt(v)];
  }

  function Answer(onset) {
    this.onset = onset;
    this.key = null;
    this.source = null;
    this.firstRt = null;
    this.changes = 0;
    this.confirmed = null;
  }
  Answer.prototype.set = function (key, source, t) {
    if (this.key !== null && key !== this.key) this.changes += 1;
    this.key = key;
    this.source = source;
    if (this.firstRt === null) this.firstRt = (t - this.onset) / 1000;
  };

  class AffectlabMotionPlugin {
    constructor(jsPsych) {
      this.jsPsych = jsPsych;
    }

    static {
      this.info = info;
    }

    trial(display_element, trial) {
      var self = this;
      var player = window.AffectlabPlayer;
      if (!player) throw new Error("affectlab-motion: stimuli/web/motion-player.js is not loaded");
      if (typeof trial.stimulus === "string") {
        fetch(trial.stimulus, {credentials: "same-origin"}).then(function (r) {
          if (!r.ok) throw new Error("affectlab-motion: " + trial.stimulus + ": HTTP " + r.status);
          return r.json();
        }).then(function (json) {
          self.run(display_element, trial, player.decode(json));
        });
        return;
      }
      var stim = trial.stimulus && trial.stimulus.xy ? trial.stimulus : player.decode(trial.stimulus);
      this.run(display_element, trial, stim);
    }

    run(display_element, trial, stim) {
      var jsPsych = this.jsPsych, player = window.AffectlabPlayer;
      var q = trial.question, design = trial.design || {}, hz = trial.refresh_hz, period = 1000 / hz;
      var texts = Object.assign({}, DEFAULT_TEXTS, trial.texts || {});
      var choice = q.type === "choice";
      var values = choice ? q.choices.map(function (c) { return String(c.key); })
        : range(q.low, q.high).map(String);
      var numberKeys = choice || (q.low >= 0 && q.high <= 9);
      var midpoint = choice ? null : Math.floor((q.low + q.high) / 2);
      var loopMs = 1000 * stim.nFrames / stim.fps;
      var minViewMs = 1000 * (design.min_view_loops ? design.min_view_loops * stim.nFrames / stim.fps
        : (design.min_view_s || 0));
      var deadlineMs = design.deadline_s == null ? null : 1000 * design.deadline_s;
      var maxMs = design.max_presentation_s == null ? null : 1000 * design.max_presentation_s;
      var itiMs = 1000 * (design.iti_s || 0);
      var fixation = design.fixation || {};
      var fixationMs = 1000 * (design.fixation_s != null ? design.fixation_s : (fixation.duration_s || 0));

      // the page: progress, stimulus, question, labels, slider, answer line, keys (the lab's trial_page)
      var root = el("div", "affectlab-trial affectlab-trial-" + q.type);
      var progress = el("div", "affectlab-progress", trial.progress || "\u00a0");
      var canvas = el("canvas", "affectlab-stimulus");
      var dpr = window.devicePixelRatio || 1, scale = trial.scale;
      canvas.width = Math.round(stim.width * scale * dpr);
      canvas.height = Math.round(stim.height * scale * dpr);
      canvas.style.width = stim.width * scale + "px";
      canvas.style.height = stim.height * scale + "px";
      var question = el("div", "affectlab-question", q.text || "");
      var labels = el("div", "affectlab-labels", choice
        ? q.choices.map(function (c) { return c.key + ": " + c.label; }).join("\u2003\u2003")
        : q.low + " = " + (q.low_label || "") + "   \u2026   " + q.high + " = " + (q.high_label || ""));
      var slider = null;
      if (!choice) {
        slider = el("input", "affectlab-slider unset");
        slider.type = "range";
        slider.min = q.low;
        slider.max = q.high;
        slider.step = 1;
        slider.value = midpoint;
        slider.tabIndex = -1;   // keys are the trial's, not the slider's
        slider.addEventListener("keydown", function (e) { e.preventDefault(); });
      }
      var answerLine = el("div", "affectlab-answer", "\u00a0");
      var how = choice ? fill(texts.choose, {n: q.choices.length})
        : numberKeys ? fill(texts.rate_keys, {low: q.low, high: q.high}) : texts.rate_arrows;
      var keysLine = el("div", "affectlab-keys", how + "\u2003\u2003" + texts.confirm);
      [progress, canvas, question, labels].concat(slider ? [slider] : [], [answerLine, keysLine])
        .forEach(function (e) { root.appendChild(e); });
      display_element.innerHTML = "";
      display_element.appendChild(root);
      var ctx = canvas.getContext("2d");
      var opts = {scale: scale * dpr};
      var pageParts = [progress, question, labels, answerLine, keysLine].concat(slider ? [slider] : []);
      var answerParts = [labels, keysLine].concat(slider ? [slider] : []);
      function show(parts, on) {
        parts.forEach(function (p) { p.style.visibility = on ? "visible" : "hidden"; });
      }
      show(pageParts, false);   // the interval and the fixation: the stimulus's area only

      var phase = itiMs > 0 ? "iti" : fixationMs > 0 ? "fixation" : "stimulus";
      var itiStart = null, fixationStart = null, onset = null, hiddenAt = null, answersFrom = null;
      var log = new FrameLog(stim.fps, hz), intervals = [], prevT = null, framesDrawn = 0, dropped = 0;
      var answer = null, earlyKeys = 0, finished = false, rafId = null, lastT = null;
      var listenStart = performance.now();

      function valueOf(key) {
        if (key === null) return null;
        return choice ? q.choices[values.indexOf(key)].label : parseInt(key, 10);
      }
      function setAnswer(key, source, t) {
        answer.set(key, source, t);
        if (slider) {
          slider.value = key;   // the marker follows the keys
          slider.classList.remove("unset");
        }
        answerLine.textContent = fill(texts.your_answer, {answer: valueOf(key)});
      }
      function taking(t) {
        return onset !== null && (minViewMs <= 0 || t - onset >= minViewMs);
      }

      function onKey(info) {
        if (finished) return;
        var t = listenStart + info.rt;   // the key's time on performance.now()'s clock (jsPsych's rt, ms)
        if (onset === null || t < onset) return;   // before the stimulus was on the screen: not an answer to it
        if (deadlineMs !== null && t - onset >= deadlineMs) return;   // the next frame times the trial out
        if (minViewMs > 0 && t - onset < minViewMs) {
          earlyKeys += 1;   // before the minimum viewing time, by the key's own time
          return;
        }
        var name = String(info.key).toLowerCase();   // jsPsych gives the event's own key name ("Enter")
        var key = ({enter: "return", arrowleft: "left", arrowright: "right"})[name] || name;
        if (numberKeys && values.indexOf(key) >= 0) {
          setAnswer(key, "keyboard", t);
        } else if (!numberKeys && (key === "left" || key === "right")) {
          var v = answer.key === null ? midpoint
            : Math.min(Math.max(parseInt(answer.key, 10) + (key === "right" ? 1 : -1), q.low), q.high);
          setAnswer(String(v), "keyboard", t);
        } else if (key === "return" && answer.key !== null) {
          answer.confirmed = t;
          finish(false, t);
        }
      }
      var listener = jsPsych.pluginAPI.getKeyboardResponse({
        callback_function: onKey, valid_responses: "ALL_KEYS", rt_method: "performance", persist: true,
        allow_held_key: false
      });
      if (slider) {
        slider.addEventListener("input", function (e) {
          var t = e.timeStamp || performance.now();
          if (finished || onset === null || !taking(t)) {
            if (answer && answer.key !== null) slider.value = answer.key;
            return;
          }
          if (slider.value !== answer.key) setAnswer(String(slider.value), "mouse", t);
        });
      }

      function frame(t) {
        if (finished) return;
        lastT = t;
        if (phase === "iti") {
          if (itiStart === null) itiStart = t;
          player.clear(ctx, stim, opts);
          if (t + period - itiStart >= itiMs - period / 2) phase = fixationMs > 0 ? "fixation" : "stimulus";
        } else if (phase === "fixation") {
          if (fixationStart === null) fixationStart = t;
          player.drawFixation(ctx, stim, {shape: fixation.shape || fixation.look, size: fixation.size || fixation.size_px,
                                          colour: fixation.colour}, opts);
          if (t + period - fixationStart >= fixationMs - period / 2) phase = "stimulus";
        } else {
          stimulusFrame(t);
        }
        if (!finished) rafId = requestAnimationFrame(frame);
      }

      function stimulusFrame(t) {
        if (onset === null) {
          onset = t;
          answer = new Answer(onset);
          show([progress, question, answerLine], true);
        }
        var elapsed = t - onset;
        if (deadlineMs !== null && elapsed >= deadlineMs) {
          finish(true, t);
          return;
        }
        if (answersFrom === null && taking(t)) {
          answersFrom = elapsed;
          show(answerParts, true);   // the answer line's labels, slider and keys appear once answers are taken
        }
        var k = log.refreshAt(t), f = log.planned(k);
        var visible = maxMs === null || elapsed < maxMs - period / 2;
        if (visible) {
          player.drawFrame(ctx, stim, f, opts);
          framesDrawn += 1;
        } else {
          if (hiddenAt === null) hiddenAt = t;
          player.clear(ctx, stim, opts);
        }
        log.flipped(t, k, f);
        if (prevT !== null) {
          intervals.push(t - prevT);
          if (t - prevT > DROPPED_FRAME * period) dropped += 1;
        }
        prevT = t;
      }

      function finish(timedOut, t) {
        if (finished) return;
        finished = true;
        if (rafId !== null) cancelAnimationFrame(rafId);
        jsPsych.pluginAPI.cancelKeyboardResponse(listener);
        var end = t != null ? t : (lastT || performance.now());
        var rtMs = (answer.confirmed !== null ? answer.confirmed : end) - onset;
        var ms = meanSd(intervals);
        function span(a, b) { return a !== null && b !== null ? round((b - a) / 1000, 4) : null; }
        var data = {
          response: timedOut ? null : valueOf(answer.key),
          response_key: timedOut ? null : answer.key,
          response_source: timedOut ? null : answer.source,
          text_answer: null,
          rt_s: timedOut ? null : round(rtMs / 1000, 4),
          first_rt_s: answer.firstRt === null ? null : round(answer.firstRt, 4),
          changes: answer.changes,
          loops_seen: Math.floor(rtMs / loopMs),
          onset_s: round(onset / 1000, 6),
          frame_interval_mean_ms: round(ms[0], 3), frame_interval_sd_ms: round(ms[1], 3),
          repeated_frames: log.repeated(), dropped_frames: dropped,
          fixation_shown_s: span(fixationStart, onset),
          iti_shown_s: span(itiStart, fixationStart !== null ? fixationStart : onset),
          answers_from_s: answersFrom === null ? null : round(answersFrom / 1000, 4),
          early_keys: earlyKeys,
          stimulus_shown_s: span(onset, hiddenAt !== null ? hiddenAt : end),
          timed_out: timedOut,
          frames_drawn: framesDrawn
        };
        display_element.innerHTML = "";
        jsPsych.finishTrial(data);
      }

      rafId = requestAnimationFrame(frame);
    }
  }

  function range(lo, hi) {
    var out = [];
    for (var v = lo; v <= hi; v++) out.push(v);
    return out;
  }

  return AffectlabMotionPlugin;
})(jsPsychModule);
