// Shared by every dashboard page: the header (nav + researcher token), API calls with the bearer token,
// DOM building (text only through textContent), figure cards with CSV/JSON downloads, progress bars, job polling.

const TOKEN_KEY = "demoshape.researcherToken";
const PAGES = [
  ["index.html", "Overview"],
  ["demos.html", "Demonstrations"],
  ["player.html", "Episode player"],
  ["analyses.html", "Analyses"],
  ["runs.html", "Runs"],
  ["compare.html", "Compare"],
  ["sweep.html", "Sweeps"],
  ["study.html", "Studies"],
];

export const token = () => sessionStorage.getItem(TOKEN_KEY) || "";

/** An element: attrs (class, dataset, on* handlers, properties) and children (strings become text nodes). */
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs || {})) {
    if (value === undefined || value === null || value === false) continue;
    if (key === "class") node.className = value;
    else if (key === "dataset") Object.assign(node.dataset, value);
    else if (key.startsWith("on")) node.addEventListener(key.slice(2), value);
    else if (key in node && typeof value !== "string") node[key] = value;
    else node.setAttribute(key, value === true ? "" : value);
  }
  for (const child of children.flat()) {
    if (child === undefined || child === null || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

export class ApiError extends Error {
  constructor(status, code, message) {
    super(message);
    this.status = status;
    this.code = code;
  }
}

/** JSON from the API with the researcher token; errors become ApiError (and 401/403 show the token banner). */
export async function api(path, { method = "GET", body, headers = {} } = {}) {
  const h = { ...headers };
  const used = token();
  if (used) h.Authorization = `Bearer ${used}`;
  if (body !== undefined) h["Content-Type"] = "application/json";
  let response;
  try {
    response = await fetch(path, { method, headers: h, body: body === undefined ? undefined : JSON.stringify(body) });
  } catch (err) {
    throw new ApiError(0, "offline", `the server did not answer (${err.message})`);
  }
  const text = await response.text();
  let doc = null;
  try { doc = text ? JSON.parse(text) : null; } catch { doc = null; }
  if (!response.ok) {
    const e = doc && doc.error ? doc.error : { code: "error", message: text.slice(0, 200) || response.statusText };
    // an answer to a request sent with a token since replaced says nothing about the current one
    if ((response.status === 401 || response.status === 403) && used === token()) authProblem(response.status);
    throw new ApiError(response.status, e.code, e.message);
  }
  if (used === token()) authOk();
  return doc;
}

export const qs = (params) => {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) {
    if (v === undefined || v === null || v === "") continue;
    for (const item of Array.isArray(v) ? v : [v]) q.append(k, item);
  }
  const s = q.toString();
  return s ? `?${s}` : "";
};

// --- header and messages -------------------------------------------------------------------------------------

let banner;

function authProblem(status) {
  if (!banner) return;
  banner.hidden = false;
  banner.textContent = status === 401
    ? "This page needs the researcher token: paste it into the token field at the top right and press Save."
    : "The server did not accept the researcher token (403): check the token field at the top right.";
  document.body.dataset.auth = "bad";
}

function authOk() {
  if (banner && document.body.dataset.auth === "bad") banner.hidden = true;
  document.body.dataset.auth = "ok";
}

/** The header (brand, nav, token field) and the page title; returns the page's <main>. */
export function page(title, subtitle = "") {
  const here = location.pathname.split("/").pop() || "index.html";
  const active = { "run.html": "runs.html", "analysis.html": "analyses.html" }[here] || here;
  const input = el("input", { type: "password", id: "token", placeholder: "researcher token", autocomplete: "off",
    value: token(), "aria-label": "Researcher token" });
  const state = el("span", { class: "token-state", id: "token-state" }, token() ? "saved" : "not set");
  const form = el("form", {
    class: "token", onsubmit: (ev) => {
      ev.preventDefault();
      sessionStorage.setItem(TOKEN_KEY, input.value.trim());
      state.textContent = input.value.trim() ? "saved" : "not set";
      document.dispatchEvent(new CustomEvent("token-changed"));
    },
  }, el("label", { for: "token" }, "Token"), input, el("button", { type: "submit" }, "Save"), state);
  const nav = el("nav", {}, PAGES.map(([href, label]) =>
    el("a", { href, class: href === active ? "active" : "" }, label)));
  const top = document.getElementById("top");
  top.replaceChildren(el("a", { class: "brand", href: "index.html" }, "demoshape"), nav, form);
  banner = el("div", { class: "banner", id: "auth-banner", role: "alert", hidden: true });
  const main = document.getElementById("main");
  main.replaceChildren(banner, el("div", { class: "title" }, el("h1", {}, title),
    subtitle ? el("p", { class: "sub" }, subtitle) : null));
  return main;
}

/** Re-run ``load`` when the token is saved (the first load may have failed for want of it). */
export function onToken(load) {
  document.addEventListener("token-changed", () => load());
}

export function card(title, ...children) {
  return el("section", { class: "card" }, title ? el("h2", {}, title) : null, ...children);
}

export function message(node, text, kind = "error") {
  node.replaceChildren(text ? el("p", { class: `msg ${kind}` }, text) : "");
}

export const fmt = (x, digits = 0) => x === null || x === undefined || Number.isNaN(x) ? "-"
  : Number(x).toLocaleString("en-US", { maximumFractionDigits: digits, minimumFractionDigits: digits });

export function table(headers, rows, cls = "") {
  return el("table", { class: cls },
    headers.length ? el("thead", {}, el("tr", {}, headers.map((h) => el("th", {}, h)))) : null,
    el("tbody", {}, rows.map((r) => el("tr", {}, r.map((c) => el("td", {}, c))))));
}

export function when(iso) {
  if (!iso) return "-";
  const d = new Date(iso);
  return d.toLocaleString("en-GB", { dateStyle: "short", timeStyle: "medium" });
}

// --- downloads -----------------------------------------------------------------------------------------------

export function download(name, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = el("a", { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

const csvCell = (v) => {
  if (v === null || v === undefined) return "";
  const s = String(v);
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
};

/** The traces' columns: x and y of every trace (a heatmap gives x, y, z in long form), side by side. */
export function figureCsv(fig) {
  const columns = [];
  fig.data.forEach((t, i) => {
    const name = t.name || `trace ${i + 1}`;
    if (Array.isArray(t.z) && Array.isArray(t.z[0])) {
      const xs = [], ys = [], zs = [];
      t.z.forEach((row, r) => row.forEach((z, c) => {
        xs.push(t.x ? t.x[c] : c);
        ys.push(t.y ? t.y[r] : r);
        zs.push(z);
      }));
      columns.push([`${name} x`, xs], [`${name} y`, ys], [`${name} z`, zs]);
    } else {
      if (Array.isArray(t.x)) columns.push([`${name} x`, t.x]);
      if (Array.isArray(t.y)) columns.push([`${name} y`, t.y]);
      if (Array.isArray(t.text) && t.mode === "text") columns.push([`${name} text`, t.text]);
    }
  });
  const n = Math.max(0, ...columns.map(([, v]) => v.length));
  const lines = [columns.map(([h]) => csvCell(h)).join(",")];
  for (let i = 0; i < n; i++) lines.push(columns.map(([, v]) => csvCell(v[i])).join(","));
  return lines.join("\n") + "\n";
}

/** A fetch with the token that saves the answer as a file (for links the browser cannot authorise itself). */
export async function downloadApi(path, name) {
  const doc = await api(path);
  download(name, JSON.stringify(doc, null, 1), "application/json");
}

// --- figures -------------------------------------------------------------------------------------------------

const PLOT_CONFIG = { responsive: true, displaylogo: false, modeBarButtonsToRemove: ["lasso2d", "select2d"] };

/** A card holding one Plotly graph, its controls, CSV/JSON buttons and a message line. */
export function figureCard(title, slug, { controls = [], tall = false } = {}) {
  const graph = el("div", { class: `graph${tall ? " tall" : ""}`, id: `fig-${slug}`, dataset: { figure: slug } });
  const note = el("div", { class: "note" });
  let current = null;
  const csv = el("button", { type: "button", class: "small", disabled: true, dataset: { download: "csv" },
    onclick: () => current && download(`${slug}.csv`, figureCsv(current), "text/csv") }, "CSV");
  const json = el("button", { type: "button", class: "small", disabled: true, dataset: { download: "json" },
    onclick: () => current && download(`${slug}.json`, JSON.stringify(current), "application/json") }, "JSON");
  const root = card(null,
    el("div", { class: "card-head" }, el("h2", {}, title), el("div", { class: "controls" }, controls),
      el("div", { class: "downloads" }, csv, json)),
    note, graph);
  root.classList.add("figure");
  return {
    root, graph, note,
    /** Fetch a figure and draw it; the previous drawing stays on an error. */
    async draw(path) {
      try {
        const fig = await api(path);
        fig.layout = { ...fig.layout, autosize: true, height: undefined, margin: { l: 60, r: 30, t: 50, b: 50 } };
        if (!fig.layout.title || !fig.layout.title.text) fig.layout.title = undefined;
        const aspect = fig.layout.meta && fig.layout.meta.aspect;
        if (aspect) {  // a maze: as tall as its shape needs, within reason
          const width = graph.clientWidth || 600;
          graph.style.height = `${Math.round(Math.min(700, Math.max(280, (width - 140) * aspect + 170)))}px`;
        }
        await Plotly.react(graph, fig.data, fig.layout, PLOT_CONFIG);
        current = fig;
        csv.disabled = json.disabled = false;
        message(note, "");
        return fig;
      } catch (err) {
        message(note, err.message, err.status === 404 ? "info" : "error");
        return null;
      }
    },
    clear(text) {
      Plotly.purge(graph);
      current = null;
      csv.disabled = json.disabled = true;
      message(note, text, "info");
    },
  };
}

// --- jobs ----------------------------------------------------------------------------------------------------

export function badge(status) {
  return el("span", { class: `badge ${status}` }, status);
}

/** A progress bar for a job: the fill, the percentage and a line of what it is doing. */
export function progressBar() {
  const fill = el("div", { class: "fill" });
  const pct = el("span", { class: "pct" }, "0 %");
  const line = el("div", { class: "progress-line" });
  const bar = el("div", { class: "progress", role: "progressbar", "aria-valuemin": "0", "aria-valuemax": "100",
    "aria-valuenow": "0" }, fill, pct);
  const root = el("div", { class: "job-progress" }, bar, line);
  return {
    root,
    set(job) {
      const p = Math.round(1000 * (job.progress || 0)) / 10;
      fill.style.width = `${p}%`;
      fill.dataset.status = job.status;
      pct.textContent = `${p} %`;
      bar.setAttribute("aria-valuenow", String(p));
      bar.dataset.status = job.status;
      const bits = [job.status];
      if (job.kind === "run") bits.push(`${fmt(job.episodes_done)} of ${fmt(job.episodes_total)} run-episodes`);
      else bits.push(`${job.done} of ${job.total}`);
      if (job.stage && job.status === "running") bits.push(job.stage);
      if (job.eta_s !== null && job.eta_s !== undefined && job.status === "running") bits.push(`about ${fmt(job.eta_s)} s left`);
      if (job.error) bits.push(`error: ${job.error}`);
      line.replaceChildren(...bits.map((b, i) => (i === 0 ? badge(b) : el("span", {}, b))));
    },
  };
}

export const finished = (job) => ["succeeded", "failed", "cancelled"].includes(job.status);

/** Poll a job every ``every`` ms until it ends; ``update`` sees each state. Returns the last state. */
export async function follow(jobId, update, every = 1000) {
  for (;;) {
    let job;
    try {
      job = await api(`/api/jobs/${encodeURIComponent(jobId)}`);
    } catch (err) {
      if (err.status === 404) throw err;
      await new Promise((r) => setTimeout(r, every));
      continue;
    }
    update(job);
    if (finished(job)) return job;
    await new Promise((r) => setTimeout(r, every));
  }
}

export function field(label, input, hint = "") {
  return el("label", { class: "field" }, el("span", { class: "label" }, label), input,
    hint ? el("span", { class: "hint" }, hint) : null);
}

export const param = (name) => new URLSearchParams(location.search).get(name);
