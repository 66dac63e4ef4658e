// /about: what the site is, how a bout is scored (with a drawing) and how ratings work, in a
// visitor's words; the rules in full are docs/arena-rules.md, docs/classic-rules.md, docs/ladder.md.

import { h, clear } from "../util.js";

export async function render(main) {
  document.title = "About · SodaSumo";
  clear(main).append(
    h("div", { class: "page-head" }, h("h1", {}, "About SodaSumo")),
    h("section", { class: "card prose" },
      h("h2", {}, "What this is"),
      h("p", {}, "SodaSumo is sumo wrestling for SodaConstructor creatures: models made of masses, springs and ",
        "muscles that pulse to a shared wave. Two creatures start facing each other on a flat floor, walk, meet and push. ",
        "The server plays every bout with one deterministic engine, so a bout replays the same everywhere."),
      h("p", {}, h("a", { href: "/build" }, "Build a creature"), " in the browser, or ", h("a", { href: "/upload" }, "upload"),
        " a SodaConstructor XML file. A new model meets the others on the ladder and takes its place on the ",
        h("a", { href: "/" }, "ladder"), ". ", h("a", { href: "/tv" }, "TV"), " shows bouts as they are played.")),
    h("section", { class: "card prose", "aria-labelledby": "scoring-title" },
      h("h2", { id: "scoring-title" }, "How a bout is scored"),
      scoringDrawing(),
      h("p", {}, "The moment the two creatures first touch, the place where they touch is marked (the green line, ",
        h("em", {}, "c"), "). When the time is up, the score is how far the front of each creature has been pushed past that line: ",
        h("code", {}, "score = ((left's right edge − c) + (right's left edge − c)) / 20"), ", rounded towards zero."),
      h("p", {}, "Above zero, the left (blue) creature pushed the meeting point to the right and wins; below zero, the right ",
        "(orange) one wins; zero is a draw. Without any contact, ", h("em", {}, "c"), " is the middle of the arena.")),
    h("section", { class: "card prose", "aria-labelledby": "rating-title" },
      h("h2", { id: "rating-title" }, "How ratings work"),
      h("p", {}, "Every two models on the ladder meet once, in a match of two bouts with the sides swapped, so neither gets ",
        "the better side. The match points are its score as the left side minus the other's score as the left side: ",
        "above zero is a win."),
      h("p", {}, "Ratings come from a fit to every match at once (a Bradley-Terry model with draws, on the Elo scale: 1500 is ",
        "the middle and 400 points are odds of 10 to 1). The ± is one standard deviation: it shrinks as a model plays more. ",
        "A model marked provisional has too few matches for its rating to settle.")),
    h("section", { class: "card prose" },
      h("h2", {}, "For programmers"),
      h("p", {}, "Everything the pages do goes through a REST API: ", h("a", { href: "/api/openapi.yaml", class: "openapi-link" }, "/api/openapi.yaml"),
        " describes it. The replay format and the live WebSocket are documented with the source.")));
}

/** Two creatures, the first-contact line and the two edges the score measures, as an SVG. */
function scoringDrawing() {
  const ns = "http://www.w3.org/2000/svg";
  const el = (tag, attrs, text) => {
    const e = document.createElementNS(ns, tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
    if (text) e.textContent = text;
    return e;
  };
  const svg = el("svg", { viewBox: "0 0 600 220", class: "scoring-drawing", role: "img",
    "aria-label": "The left creature has pushed the right one: both front edges are right of the first-contact line, so the score is positive and left wins" });
  svg.append(
    el("rect", { x: 0, y: 170, width: 600, height: 50, fill: "#efe6d8" }),
    el("line", { x1: 0, y1: 170, x2: 600, y2: 170, stroke: "#8a6d46", "stroke-width": 2 }),
    // The left creature: a blue box on two legs, front edge at x = 330.
    el("polygon", { points: "190,170 210,120 330,120 330,170 300,170 280,140 240,140 220,170", fill: "#dbe8fd", stroke: "#1c64d6", "stroke-width": 3 }),
    // The right creature, front edge at x = 334 (touching).
    el("polygon", { points: "334,170 334,105 440,105 470,170 440,170 420,140 370,140 360,170", fill: "#fde3d3", stroke: "#d9480f", "stroke-width": 3 }),
    el("line", { x1: 270, y1: 40, x2: 270, y2: 190, stroke: "#16a34a", "stroke-width": 3, "stroke-dasharray": "8 5" }),
    el("text", { x: 270, y: 30, "text-anchor": "middle", fill: "#16a34a", "font-size": 15, "font-weight": 700 }, "c: first contact"),
    el("line", { x1: 300, y1: 40, x2: 300, y2: 190, stroke: "#6b7280", "stroke-width": 1, "stroke-dasharray": "4 6" }),
    el("text", { x: 10, y: 30, fill: "#5f6b7d", "font-size": 14 }, "When the time is up:"),
    el("text", { x: 300, y: 205, "text-anchor": "middle", fill: "#6b7280", "font-size": 12 }, "centre"),
    arrow(el, 270, 330, 86, "#1c64d6", "left's right edge − c"),
    arrow(el, 270, 334, 66, "#d9480f", "right's left edge − c"),
  );
  return h("figure", { class: "scoring-figure" }, svg,
    h("figcaption", { class: "muted small" }, "Both front edges end right of the first contact: the score is above zero and blue, on the left, wins."));
}

function arrow(el, x0, x1, y, color, label) {
  const g = el("g", {});
  g.append(
    el("line", { x1: x0, y1: y, x2: x1 - 6, y2: y, stroke: color, "stroke-width": 3 }),
    el("polygon", { points: `${x1},${y} ${x1 - 9},${y - 5} ${x1 - 9},${y + 5}`, fill: color }),
    el("text", { x: x1 + 8, y: y + 5, fill: color, "font-size": 13, "font-weight": 700 }, label));
  return g;
}
