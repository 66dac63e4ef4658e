// The process's open-file limit: raised from its soft to its hard value at
// start, so the connection cap (http/connection_limiter) can sit below it.
#pragma once

namespace soda::server {

struct file_limit {
  long before = 0;  // the soft limit found
  long now = 0;     // the soft limit after raising it
  long hard = 0;
};

file_limit raise_file_limit();

// The connections the server may hold when `configured` is 0: the file limit
// less a reserve for the database, logs and the WebSocket sessions' moves.
int connection_cap(const file_limit& f, int configured);

}  // namespace soda::server
