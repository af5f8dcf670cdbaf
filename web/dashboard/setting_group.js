// A fieldset of the inputs of one group of settings (x-group in /openapi.json), built from the schema alone:
// the run and the analysis forms both carry the agent space and L choices this way.
import { el, field } from "./common.js";
import { groupForm, groupValues } from "./settings.js";

/** The fieldset (filled by load) and the request values of what is typed in it. */
export function settingGroup(prefix, legend) {
  const grid = el("div", { class: "form-grid" });
  const root = el("fieldset", { id: `${prefix}-group` }, el("legend", {}, legend), grid);
  let form = [];
  const inputs = {};
  return {
    root,
    load(doc, path, group) {
      form = groupForm(doc, path, group);
      grid.replaceChildren(...form.map((f) => {
        const id = `${prefix}-${f.name.replaceAll("_", "-")}`;
        let input;
        if (f.kind === "choice") {
          input = el("select", { id }, ...f.options.map((o) => el("option", { value: o, selected: o === f.value }, o)));
        } else if (f.kind === "list") {
          input = el("input", { id, value: f.value, placeholder: "empty", pattern: "[-0-9., e]*" });
        } else {
          input = el("input", { id, type: "number" });
          for (const [attr, value] of Object.entries(f.attrs)) input.setAttribute(attr, value);
        }
        input.title = f.help;
        inputs[f.name] = input;
        return field(f.label, input);
      }));
    },
    values: () => groupValues(form, Object.fromEntries(Object.entries(inputs).map(([k, i]) => [k, i.value]))),
  };
}
