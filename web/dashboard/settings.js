// The forms' defaults, bounds and condition kinds, read from the server's /openapi.json: the API's request models
// are generated from the domain's settings, so no page writes a default of its own. No DOM here (a test runs
// these functions under Node against the app's schema).

/** The request body's fields of an operation: default, type, bounds, enum (with descriptions), item field. */
export function requestFields(doc, path, method = "post") {
  const body = resolve(doc, doc.paths[path][method].requestBody.content["application/json"].schema);
  return Object.fromEntries(Object.entries(body.properties).map(([name, prop]) => [name, field(doc, prop)]));
}

function resolve(doc, schema) {
  let s = schema;
  while (s && s.$ref) s = doc.components.schemas[s.$ref.split("/").pop()];
  return s;
}

function field(doc, prop) {
  const p = resolve(doc, prop);
  const branch = (p.anyOf || []).map((s) => resolve(doc, s)).find((s) => s.type !== "null") || p;
  return {
    default: p.default === undefined ? null : p.default,
    type: branch.type,
    minimum: branch.minimum,
    maximum: branch.maximum,
    exclusiveMinimum: branch.exclusiveMinimum,
    exclusiveMaximum: branch.exclusiveMaximum,
    enum: branch.enum,
    group: p["x-group"] || null,
    title: p.title || "",
    description: p.description || "",
    descriptions: branch["x-enum-descriptions"],
    item: branch.items ? field(doc, branch.items) : null,
    fields: branch.properties
      ? Object.fromEntries(Object.entries(branch.properties).map(([name, sub]) => [name, field(doc, sub)])) : null,
  };
}

/** Attributes of an <input type=number>: the default as its value, the bounds as min/max (an input cannot
 * exclude a bound, so an exclusive one becomes min or max and the server refuses the bound itself). */
export function numberInput(f) {
  const attrs = { step: f.type === "integer" ? "1" : "any" };
  if (f.default !== null) attrs.value = String(f.default);
  const min = f.minimum ?? f.exclusiveMinimum;
  const max = f.maximum ?? f.exclusiveMaximum;
  if (min !== undefined) attrs.min = String(min);
  if (max !== undefined) attrs.max = String(max);
  return attrs;
}

/** A list default as the text of a comma-separated input. */
export const listText = (f) => f.default.map(String).join(", ");

/** The choices of a list of enum values: value, description, and whether the default includes it. */
export const choices = (f) => f.item.enum.map((value, i) => ({
  value, description: (f.item.descriptions || [])[i] || "", checked: (f.default || []).includes(value),
}));

export const RUN_NUMBERS = ["runs", "episodes", "alpha", "gamma", "epsilon", "scale", "seed", "beacon_draws"];

/** Everything the run form takes from the schema. */
export function runForm(doc) {
  const f = requestFields(doc, "/api/runs");
  return {
    maze: f.maze.default,
    conditions: choices(f.conditions),
    ...Object.fromEntries(RUN_NUMBERS.map((name) => [name, numberInput(f[name])])),
  };
}

/** Everything the analysis form takes from the schema. */
export function analysisForm(doc) {
  const f = requestFields(doc, "/api/analyses");
  const r = f.radii.item;
  return { radii: listText(f.radii), radiiHint: `comma separated, ${r.minimum}-${r.maximum}`,
    beacon_seed: numberInput(f.beacon_seed), min_length: numberInput(f.filter.fields.min_length) };
}

/** The inputs of a group of settings (``x-group`` in the schema), in schema order: a choice is a select, a list
 * a comma-separated text, a number an <input type=number>. No page names these settings: a new one appears. */
export function groupForm(doc, path, group) {
  const f = requestFields(doc, path);
  return Object.entries(f).filter(([, x]) => x.group === group).map(([name, x]) => {
    const common = { name, label: x.title, help: x.description };
    if (x.enum) return { ...common, kind: "choice", value: x.default, options: x.enum };
    if (x.type === "array") return { ...common, kind: "list", value: listText(x) };
    return { ...common, kind: "number", attrs: numberInput(x) };
  });
}

/** The request values of a group's inputs ({name: text} as typed): numbers as numbers, lists as arrays. */
export function groupValues(form, texts) {
  return Object.fromEntries(form.map((f) => {
    const text = String(texts[f.name] ?? "").trim();
    if (f.kind === "list") return [f.name, text.split(/[ ,]+/).filter(Boolean).map(Number)];
    if (f.kind === "number") return [f.name, Number(text === "" ? f.attrs.value : text)];
    return [f.name, text || f.value];
  }));
}

export const AGENT_GROUP = "agent";

let cached;
/** The server's OpenAPI document, fetched once per page. */
export function openapi() {
  cached ??= fetch("/openapi.json").then((r) => {
    if (!r.ok) throw new Error(`/openapi.json answered ${r.status}`);
    return r.json();
  });
  return cached;
}
