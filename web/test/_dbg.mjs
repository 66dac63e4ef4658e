import { startServer, client } from "./helpers.mjs";
const server = await startServer({ args: ["--seconds", "3", "--placement-matches", "2", "--min-round-interval", "0"] });
const api = client(server.url);
try {
  const r = await api.get("/api/ladder?limit=50");
  console.log(r.status, r.json.ladder.length, r.json.ladder.map((e) => e.model.name).join(", "));
  const t = await fetch(server.url + "/templates/inchworm.xml", { headers: { Accept: "application/json" } });
  console.log(t.status, t.headers.get("content-type"), (await t.text()).slice(0, 60));
} finally { await server.stop(); }
