// What the storage tests share: a real SQLite file in a temporary folder,
// and rows shaped like the ones the upload handler and the workers write.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "server_fixture.hpp"
#include "storage/store.hpp"

namespace soda::test {

struct store_fixture : ::testing::Test {
  temp_dir dir;
  std::string db = (dir.path() / "test.db").string();

  static server::storage::new_model fake_model(server::storage::row_id owner, int n) {
    return {owner, "m" + std::to_string(n), "<xml/>", "hash" + std::to_string(n), 3, 2, 1};
  }
  static server::storage::stored_result result(int score) {
    server::storage::stored_result r;
    r.score = score;
    r.winner = score > 0 ? "left" : score < 0 ? "right" : "draw";
    r.frames = 501;
    r.trajectory_hash = "0123456789abcdef";
    return r;
  }
};

}  // namespace soda::test
