/*
 * affectlab motion player: draws a stimulus's points file (format affectlab-points/1,
 * written by stimuli/points_file.py beside every stimulus MP4) on a 2-D canvas, as the lab
 * renderer (stimuli/raster.py) draws its frames: the background, then a capsule of
 * line_width around every edge whose two dots are visible, then an antialiased disc of
 * dot_radius at every visible dot (mode "points" or "both"; "stick" draws the lines only),
 * then the highlighted dot, if any, larger in its own colour.
 *
 * No dependencies. The canvas's own antialiasing (coverage of the pixel area) stands in for
 * the lab renderer's (coverage from the signed distance to the pixel centre): the two agree
 * to a level or two on the dots' and lines' rims (tests/test_canvas_player.py measures it).
 *
 *   const stim = AffectlabPlayer.decode(json);          // the file's text or parsed object
 *   AffectlabPlayer.drawFrame(ctx, stim, k, {scale: 2});   // frame k (mod n_frames), 2 canvas px per stimulus px
 *
 * decode() checks what it is given and throws an Error of one line naming the key.
 */
(function (root) {
  "use strict";

  var FORMAT = "affectlab-points/1";
  var QUANTA = [0.125, 0.25, 0.5, 1.0];
  var MODES = ["points", "stick", "both"];
  var MAX_POINTS = 4000000;

  function fail(key, why) {
    throw new Error("points file: " + key + ": " + why);
  }

  function integer(obj, key, lo, hi) {
    var v = obj[key];
    if (typeof v !== "number" || !Number.isInteger(v) || v < lo || v > hi) {
      fail(key, "must be a whole number from " + lo + " to " + hi + "; got " + JSON.stringify(v));
    }
    return v;
  }

  function number(obj, key, lo, hi, where) {
    var v = obj[key];
    if (typeof v !== "number" || !isFinite(v) || v < lo || v > hi) {
      fail((where || "") + key, "must be a number from " + lo + " to " + hi + "; got " + JSON.stringify(v));
    }
    return v;
  }

  function rgb(obj, key, where) {
    var v = obj[key];
    if (!Array.isArray(v) || v.length !== 3 || !v.every(function (c) {
      return Number.isInteger(c) && c >= 0 && c <= 255;
    })) {
      fail(where + key, "must be [r, g, b], each 0-255; got " + JSON.stringify(v));
    }
    return "rgb(" + v[0] + "," + v[1] + "," + v[2] + ")";
  }

  function bytesOf(text, key, length) {
    if (typeof text !== "string") fail(key, "must be base64 text");
    var raw;
    try {
      raw = atob(text);
    } catch (e) {
      fail(key, "not base64");
    }
    if (raw.length !== length) fail(key, "must decode to " + length + " bytes; got " + raw.length);
    var out = new Uint8Array(length);
    for (var i = 0; i < length; i++) out[i] = raw.charCodeAt(i);
    return out;
  }

  /**
   * Decode a points file (its JSON text or the parsed object) into what drawFrame draws:
   * {id, fps, width, height, nFrames, nDots, style, edges (Int32Array, pairs),
   *  xy (Float64Array, n_frames * n_dots * 2, pixels), visible (Uint8Array, n_frames * n_dots),
   *  sha256_mp4, synthetic}.
   */
  function decode(json) {
    var f = typeof json === "string" ? JSON.parse(json) : json;
    if (f === null || typeof f !== "object" || Array.isArray(f)) fail("(top level)", "must be a JSON object");
    if (f.format !== FORMAT) fail("format", "must be " + JSON.stringify(FORMAT) + "; got " + JSON.stringify(f.format));
    var n = integer(f, "n_frames", 1, MAX_POINTS), d = integer(f, "n_dots", 1, 10000);
    if (n * d > MAX_POINTS) fail("n_frames", n + " frames of " + d + " dots are over " + MAX_POINTS + " positions");
    if (QUANTA.indexOf(f.quantum) < 0) fail("quantum", "must be one of " + QUANTA.join(", ") + "; got " + JSON.stringify(f.quantum));
    var s = f.style;
    if (s === null || typeof s !== "object") fail("style", "must be an object");
    if (MODES.indexOf(s.mode) < 0 && s.mode !== "sticks") {
      fail("style.mode", "must be one of " + MODES.join(", ") + "; got " + JSON.stringify(s.mode));
    }
    var style = {
      mode: s.mode === "sticks" ? "stick" : s.mode,
      background: rgb(s, "background", "style."), dotColour: rgb(s, "dot_colour", "style."),
      lineColour: rgb(s, "line_colour", "style."),
      dotRadius: number(s, "dot_radius", 0, 1000, "style."), lineWidth: number(s, "line_width", 0, 1000, "style."),
      highlight: null
    };
    if (s.highlight) {
      var h = s.highlight;
      if (!Number.isInteger(h.dot) || h.dot < 0 || h.dot >= d) fail("style.highlight.dot", "must be a dot index below " + d);
      style.highlight = {dot: h.dot, colour: rgb(h, "colour", "style.highlight."),
                         radius: number(h, "radius", 0, 1000, "style.highlight.")};
    }
    if (!Array.isArray(f.edges)) fail("edges", "must be a list of [a, b] pairs");
    var edges = new Int32Array(2 * f.edges.length);
    f.edges.forEach(function (e, k) {
      if (!Array.isArray(e) || e.length !== 2 || !e.every(function (i) { return Number.isInteger(i) && i >= 0 && i < d; })) {
        fail("edges[" + k + "]", "must be two dot indices below " + d + "; got " + JSON.stringify(e));
      }
      edges[2 * k] = e[0];
      edges[2 * k + 1] = e[1];
    });
    var raw = bytesOf(f.points, "points", 4 * n * d), view = new DataView(raw.buffer);
    var xy = new Float64Array(2 * n * d);
    for (var i = 0; i < xy.length; i++) xy[i] = view.getInt16(2 * i, true) * f.quantum;
    var bits = bytesOf(f.visible, "visible", Math.ceil(n * d / 8)), visible = new Uint8Array(n * d);
    for (var j = 0; j < n * d; j++) visible[j] = (bits[j >> 3] >> (7 - (j & 7))) & 1;
    return {
      id: String(f.id), fps: number(f, "fps", 1, 1000), width: integer(f, "width", 16, 8192),
      height: integer(f, "height", 16, 8192), nFrames: n, nDots: d, style: style, edges: edges, xy: xy,
      visible: visible, sha256_mp4: f.sha256_mp4 || null, synthetic: f.synthetic === true
    };
  }

  function begin(ctx, stim, opts) {
    var o = opts || {}, scale = o.scale || 1;
    ctx.save();
    ctx.setTransform(scale, 0, 0, scale, o.x || 0, o.y || 0);
    ctx.fillStyle = stim.style.background;
    ctx.fillRect(0, 0, stim.width, stim.height);
  }

  function disc(ctx, x, y, r) {
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.fill();
  }

  /** Fill the stimulus's rectangle with its background (a blank, the inter-trial interval). */
  function clear(ctx, stim, opts) {
    begin(ctx, stim, opts);
    ctx.restore();
  }

  /**
   * Draw frame k (taken mod n_frames) of a decoded stimulus on ctx, the stimulus's pixel
   * (0, 0) at canvas (opts.x, opts.y), opts.scale canvas pixels per stimulus pixel.
   */
  function drawFrame(ctx, stim, k, opts) {
    var st = stim.style, d = stim.nDots;
    var f = ((k % stim.nFrames) + stim.nFrames) % stim.nFrames;
    var xy = stim.xy, vis = stim.visible, base = f * d;
    begin(ctx, stim, opts);
    if (st.lineWidth > 0 && stim.edges.length) {
      // each segment stroked on its own, as the lab renderer blends each line in turn
      ctx.strokeStyle = st.lineColour;
      ctx.lineWidth = st.lineWidth;
      ctx.lineCap = "round";
      for (var e = 0; e < stim.edges.length; e += 2) {
        var a = stim.edges[e], b = stim.edges[e + 1];
        if (!vis[base + a] || !vis[base + b]) continue;
        ctx.beginPath();
        ctx.moveTo(xy[2 * (base + a)], xy[2 * (base + a) + 1]);
        ctx.lineTo(xy[2 * (base + b)], xy[2 * (base + b) + 1]);
        ctx.stroke();
      }
    }
    var light = st.highlight ? st.highlight.dot : -1;
    if (st.mode !== "stick" && st.dotRadius > 0) {
      ctx.fillStyle = st.dotColour;
      for (var i = 0; i < d; i++) {
        if (vis[base + i] && i !== light) disc(ctx, xy[2 * (base + i)], xy[2 * (base + i) + 1], st.dotRadius);
      }
    }
    if (light >= 0 && vis[base + light] && st.highlight.radius > 0) {
      ctx.fillStyle = st.highlight.colour;
      disc(ctx, xy[2 * (base + light)], xy[2 * (base + light) + 1], st.highlight.radius);
    }
    ctx.restore();
  }

  /**
   * Draw the fixation mark at the stimulus's centre on its background, as the lab session
   * draws it (studies/session/design.py): a cross of two bars size wide and
   * max(2, round(size / 8)) thick, or a dot of diameter size; size in stimulus pixels.
   * fixation: {shape: "cross" | "dot", size, colour: [r, g, b]}.
   */
  function drawFixation(ctx, stim, fixation, opts) {
    begin(ctx, stim, opts);
    var c = fixation.colour || [255, 255, 255], size = fixation.size || 24;
    var cx = stim.width / 2, cy = stim.height / 2;
    ctx.fillStyle = "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")";
    if ((fixation.shape || fixation.look) === "dot") {
      disc(ctx, cx, cy, size / 2);
    } else {
      var bar = Math.max(2, Math.round(size / 8));
      ctx.fillRect(cx - size / 2, cy - bar / 2, size, bar);
      ctx.fillRect(cx - bar / 2, cy - size / 2, bar, size);
    }
    ctx.restore();
  }

  var api = {FORMAT: FORMAT, decode: decode, drawFrame: drawFrame, clear: clear, drawFixation: drawFixation};
  root.AffectlabPlayer = api;
  if (typeof module !== "undefined" && module.exports) module.exports = api;
})(typeof window !== "undefined" ? window : globalThis);
