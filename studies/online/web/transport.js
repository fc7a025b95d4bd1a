/* Where the page gets its study and plan and where it saves each trial (issue 23): one
 * interface, three transports, chosen by the page's <meta name="affectlab-platform">
 * (none: "self"; `affectlab online build --platform jatos|static` writes it):
 *
 *   self    affectlab online serve: GET /api/study, POST /api/consent -> plan, /api/resume,
 *           /api/trial, /api/finish (the server validates and writes each row).
 *   jatos   JATOS: study.json and plans/<slot>.json from the study's assets; each record
 *           (consent, every trial, finish) appended to the component's result data with
 *           jatos.appendResultData, one JSON line each; jatos.endStudy at the very end.
 *           jatos.js is JATOS's own script, served by JATOS beside the page (never vendored).
 *   static  any web host: the same files; the records kept in localStorage, offered as a
 *           downloadable file at the end (one JSON line each) and, when platform.json names
 *           a post_url, also posted there, one record per request.
 *
 * Without a server nothing is validated here: `affectlab online import` validates every
 * record as the server validates a post, maps the platform id to the participant through
 * the identity store, and writes the lab's session files. The participant slot (whose plan
 * runs) is ?n=K, else on JATOS ((studyResultId - 1) mod slots) + 1 (studies/online/serverless.py).
 *
 * Interface: query(), study(), consent(body), resume(), trial(index, row), finish(),
 * json(path), file(path), end(element). Errors are the page's ApiError (status 0: retry).
 */
(function () {
  "use strict";

  const RECORD = "affectlab-online-record/1";

  function server(net) {
    const file = (path) => "/" + String(path).replace(/^\/+/, "");
    return {
      platform: "self",
      query: () => location.search,
      study: () => net.apiRetried("GET", "/api/study"),
      consent: (body) => net.apiRetried("POST", "/api/consent", body),
      resume: () => net.apiRetried("POST", "/api/resume", { tab: net.tabId() }),
      trial: (trial_index, row) => net.api("POST", "/api/trial", { trial_index, tab: net.tabId(), row }),
      finish: () => net.apiRetried("POST", "/api/finish", { tab: net.tabId() }),
      json: (path) => net.apiRetried("GET", file(path)),
      file,
      end: () => {},
    };
  }

  function local(net, kind) {
    let CONF = null, INFO = null;
    const file = (path) => "study/" + String(path).replace(/^\/+/, "");

    async function getJson(path) {            // the site's own files, retried while the network is down
      for (let wait = 500; ; wait = Math.min(wait * 2, 8000)) {
        let response = null;
        try { response = await fetch(path, { cache: "no-store", credentials: "same-origin" }); } catch (e) { response = null; }
        if (response && response.ok) { net.status(""); return response.json(); }
        if (response && response.status < 500) throw new net.ApiError(response.status, `HTTP ${response.status} from ${path}`);
        net.status("The study's files cannot be reached (no network?): trying again…");
        await new Promise((r) => setTimeout(r, wait));
      }
    }
    function query() {
      if (kind !== "jatos") return location.search;
      const q = new URLSearchParams(location.search);
      const given = jatos.urlQueryParameters || {};
      for (const k of Object.keys(given)) if (!q.has(k)) q.set(k, String(given[k]));
      if (!q.get("PROLIFIC_PID") && !q.get("id") && jatos.workerId !== undefined) q.set("id", `jatos-${jatos.workerId}`);
      return "?" + q.toString();
    }
    function slot() {
      const n = new URLSearchParams(query()).get("n");
      if (n !== null) {
        if (!/^[0-9]{1,6}$/.test(n) || Number(n) < 1 || Number(n) > CONF.slots) {
          throw new net.ApiError(400, `n: must be a participant number from 1 to ${CONF.slots}; got ${n.slice(0, 12)}`);
        }
        return Number(n);
      }
      const run = kind === "jatos" ? Number(jatos.studyResultId) : NaN;
      if (Number.isInteger(run) && run >= 1) return ((run - 1) % CONF.slots) + 1;
      throw new net.ApiError(400, "This link has no participant number (n=1, 2, …): please use the link you were given.");
    }
    const run = () => net.store.get("run", null);
    function record(what, extra) {
      const r = run();
      return { format: RECORD, kind: what, site: CONF.site, slot: r.slot, run: r.run, attempt: r.attempt,
               saved_utc: new Date().toISOString(), ...extra };
    }
    async function save(rec) {
      const line = JSON.stringify(rec);
      const key = `${rec.kind}:${rec.trial_index === undefined ? "" : rec.trial_index}:${rec.attempt}`;
      const kept = net.store.get("records", []);
      if (!kept.some((k) => k.key === key)) { kept.push({ key, line }); net.store.set("records", kept); }
      if (kind === "jatos") {
        try { await jatos.appendResultData(line + "\n"); }
        catch (e) { throw new net.ApiError(0, "JATOS cannot be reached (no network?)"); }
      } else if (CONF.post_url) {
        let response;
        try {
          response = await fetch(CONF.post_url, { method: "POST", headers: { "Content-Type": "application/json" },
                                                  body: line, credentials: "omit", mode: "cors", cache: "no-store" });
        } catch (e) { throw new net.ApiError(0, "The results address cannot be reached (no network?)"); }
        if (!response.ok) throw new net.ApiError(response.status, `HTTP ${response.status} from the results address`);
      }
    }
    function saved(index) {
      const s = new Set(net.store.get("saved", []));
      if (index !== undefined) { s.add(index); net.store.set("saved", [...s]); }
      return [...s].sort((a, b) => a - b);
    }

    return {
      platform: kind,
      query,
      async study() {
        if (kind === "jatos") await new Promise((resolve) => jatos.onLoad(resolve));
        CONF = await getJson("platform.json");
        INFO = await getJson("study.json");
        return INFO;
      },
      async consent(body) {
        const k = slot();
        const plan = await getJson(`plans/${k}.json`);
        const r = { run: net.randomId(), slot: k, attempt: 1, participant_id: plan.participant_id };
        net.store.set("run", r);
        net.store.set("saved", []);
        const { tab, ...given } = body;
        await save(record("consent", { ...given, consent_form_version: INFO.consent_form_version }));
        return { participant_id: plan.participant_id, session: plan.session, token: r.run, plan };
      },
      async resume() {
        const r = run();
        if (!r) throw new net.ApiError(404, "no session of this study is kept in this browser");
        const plan = await getJson(`plans/${r.slot}.json`);
        r.attempt += 1;
        net.store.set("run", r);
        return { plan: { ...plan, attempt: r.attempt, confirmed: saved() } };
      },
      async trial(trial_index, row) {
        await save(record("trial", { trial_index, row }));
        saved(trial_index);
        return { ok: true, trial_index, duplicate: false };
      },
      async finish() {
        await save(record("finish", { trials: saved().length }));
        return { ok: true, completion_url: null };
      },
      json: (path) => getJson(file(path)),
      file,
      end(element) {
        if (kind === "jatos") { jatos.endStudy(true, "affectlab: every trial saved"); return; }
        const r = run(), lines = net.store.get("records", []).map((k) => k.line);
        const blob = new Blob([lines.join("\n") + "\n"], { type: "application/x-ndjson" });
        const a = document.createElement("a");
        a.href = URL.createObjectURL(blob);
        a.download = `${CONF.study}-${r.participant_id}-${r.run.slice(0, 8)}.jsonl`.replace(/[^A-Za-z0-9._-]/g, "_");
        a.className = "jspsych-btn affectlab-primary affectlab-download";
        a.textContent = "Download your answers";
        const p = document.createElement("p");
        p.textContent = CONF.post_url ? "Your answers were sent. You may also keep a copy:"
          : "Please download your answers and send the file to the study's team, as its instructions say:";
        element.firstChild.appendChild(p);
        element.firstChild.appendChild(a);
      },
    };
  }

  window.AffectlabTransport = {
    /** The page's transport, for the platform its <meta name="affectlab-platform"> names. */
    create(net) {
      const meta = document.querySelector('meta[name="affectlab-platform"]');
      const kind = meta ? meta.getAttribute("content") : "self";
      if (kind === "jatos" || kind === "static") return local(net, kind);
      return server(net);
    },
  };
})();
