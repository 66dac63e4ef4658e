// Entry point: the routes of the single-page app.

import { startRouter } from "./router.js";
import * as ladder from "./pages/ladder.js";
import * as model from "./pages/model.js";
import * as upload from "./pages/upload.js";
import * as bout from "./pages/bout.js";
import * as tv from "./pages/tv.js";
import * as leagues from "./pages/leagues.js";
import * as build from "./pages/build.js";
import * as about from "./pages/about.js";
import * as owner from "./pages/owner.js";

const routes = [
  [/^\/$/, ladder, "ladder"],
  [/^\/models\/(?<id>\d+)$/, model, "ladder-model"],
  [/^\/upload$/, upload, "upload"],
  [/^\/bouts\/(?<id>\d+)$/, bout, "bout"],
  [/^\/build$/, build, "build"],
  [/^\/about$/, about, "about"],
  [/^\/owner$/, owner, "owner"],
  [/^\/tv$/, tv, "tv"],
  [/^\/leagues$/, { render: leagues.renderList }, "leagues"],
  [/^\/leagues\/(?<id>\d+)$/, { render: leagues.renderLeague }, "leagues-league"],
];

startRouter(routes, document.getElementById("main"));
