// Requests handed to the api and not yet answered, in this process. A
// graceful stop waits for them (a bounded while) before the IO threads end,
// so that what the stop itself answers (503 `stopping` to queued replays)
// reaches its clients.
#pragma once

namespace soda::server::http {

int requests_in_flight();

}  // namespace soda::server::http
