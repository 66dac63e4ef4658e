# soda_common: the engine. No I/O, no Boost; everything else links it.
add_library(soda_common STATIC
  src/model.cpp
  src/model_xml.cpp
  src/utf8.cpp
  src/model_hash.cpp
  src/ruleset.cpp
  src/bout.cpp
  src/classic/body.cpp
  src/classic/broad_phase.cpp
  src/classic/link_forces.cpp
  src/classic/link_forces_wide.cpp
  src/classic/motion.cpp
  src/classic/motion_wide.cpp
  src/classic/wide.cpp
  src/classic/simulation.cpp
  src/box_grid.cpp
  src/pair_cache.cpp
  src/crossing.cpp
  src/swept_pairs.cpp
  src/arena/contact.cpp
  src/arena/contact_solver.cpp
  src/arena/failsafe.cpp
  src/arena/simulation.cpp
  src/replay_encoder.cpp
  src/replay_decoder.cpp
  src/trajectory_hash_wide.cpp
)
target_include_directories(soda_common PUBLIC include PRIVATE src)
target_link_libraries(soda_common
  PUBLIC tl::expected
  PRIVATE soda_warnings pugixml::static ${XXHASH_STATIC})
target_include_directories(soda_common PRIVATE ${XXHASH_INCLUDE_DIRS})
