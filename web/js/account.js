// The account box: register once (POST /api/accounts), keep the token in localStorage.

import { h, clear } from "./util.js";
import { api, account, ApiError } from "./api.js";

/** A box that shows the signed-in account, or a form to register; calls onChange after either. */
export function accountBox(onChange = () => {}) {
  const box = h("section", { class: "card account", "aria-labelledby": "account-title" });
  // The token of an account registered just now: shown in this box until the page changes, since
  // the server never shows it again.
  let fresh = null;
  const render = () => {
    clear(box);
    if (account.token) {
      const copy = h("button", { type: "button", class: "btn small secondary", onclick: () => {
        navigator.clipboard?.writeText(fresh).then(() => { copy.textContent = "Copied"; }, () => {});
      } }, "Copy");
      box.append(
        h("h2", { id: "account-title" }, "Account"),
        h("p", {}, "Signed in as ", h("strong", { class: "account-name" }, account.name || "(token)"), ". ",
          "Your token is kept in this browser. ", h("a", { href: `/owner?name=${encodeURIComponent(account.name || "")}`, class: "my-models" }, "My models"), "."),
        fresh ? h("div", { class: "token-once", role: "status" },
          h("p", {}, h("strong", {}, "Your token, shown this once: "), "keep it somewhere safe to sign in from another browser."),
          h("p", { class: "token-row" }, h("code", { class: "token-value" }, fresh), copy)) : null,
        h("button", { type: "button", class: "btn secondary small", onclick: () => {
          if (confirm("Forget the token? Without it you cannot upload as this account again.")) { account.forget(); render(); onChange(); }
        } }, "Sign out"),
      );
      return;
    }
    const nameInput = h("input", { id: "account-name", name: "name", required: true, pattern: "[A-Za-z0-9_.\\-]{1,32}",
      maxlength: 32, autocomplete: "username", placeholder: "e.g. alice" });
    const msg = h("p", { class: "form-error", role: "alert" });
    const tokenInput = h("input", { id: "account-token", name: "token", placeholder: "sst_…", autocomplete: "off" });
    const form = h("form", { class: "inline-form", onsubmit: async (e) => {
      e.preventDefault();
      msg.textContent = "";
      try {
        const a = await api.register(nameInput.value.trim());
        account.save(a.name, a.token);
        fresh = a.token;
        render(); onChange();
      } catch (err) {
        msg.textContent = err instanceof ApiError ? err.message : String(err);
      }
    } },
      h("label", { for: "account-name" }, "Account name"),
      nameInput,
      h("button", { type: "submit", class: "btn" }, "Register"));
    const tokenForm = h("form", { class: "inline-form", onsubmit: async (e) => {
      e.preventDefault();
      msg.textContent = "";
      const t = tokenInput.value.trim();
      if (!t) return;
      localStorage.setItem("sodasumo.token", t);
      try {
        const me = await api.me();
        account.save(me.admin ? "admin" : me.name, t);
        render(); onChange();
      } catch (err) {
        account.forget();
        msg.textContent = err instanceof ApiError ? err.message : String(err);
      }
    } },
      h("label", { for: "account-token" }, "Token"),
      tokenInput,
      h("button", { type: "submit", class: "btn secondary" }, "Use token"));
    box.append(
      h("h2", { id: "account-title" }, "Register"),
      h("p", { class: "muted" }, "Uploads and challenges need an account. The token is shown once and kept in this browser."),
      form,
      h("details", {}, h("summary", {}, "I already have a token"), tokenForm),
      msg,
    );
  };
  render();
  return box;
}
