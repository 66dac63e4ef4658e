// API tokens: 32 random bytes from OpenSSL's CSPRNG, shown to their owner once
// as "sst_" + 64 hex digits; the database keeps only their SHA-256, so a
// leaked database file reveals no working token.
#pragma once

#include <string>
#include <string_view>

namespace soda::server {

std::string new_token();
std::string token_hash(std::string_view token);  // 32 raw bytes
bool constant_time_equal(std::string_view a, std::string_view b);

}  // namespace soda::server
