// Canonical content hash: equal for two files that describe the same creature,
// whatever their ids, element order, whitespace, names or a shift in x.
#pragma once

#include <string>

#include "soda/model.hpp"

namespace soda {

// 32 lowercase hex digits (XXH3-128 of a canonical form; see docs/models.md).
std::string canonical_hash(const model& m);

}  // namespace soda
