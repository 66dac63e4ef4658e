# soda_common: the engine. No I/O, no Boost; everything else links it.
set(SODA_COMMON_SOURCES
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
  src/trajectory_hash_avx2.cpp
  src/variation.cpp
  src/bout_batch.cpp
  src/solo.cpp
)

# One library for every consumer, compiled once: position-independent with
# hidden symbols, so the Python module (a shared object) links the same objects
# as the executables, and calls inside the engine never go through the PLT.
# Debian's static pugixml and xxhash archives are not PIC, so a shared object
# that links the engine gets their shared libraries; everything else keeps the
# static archives (a `sodasumo bout` is a short process).
add_library(soda_common STATIC ${SODA_COMMON_SOURCES})
set_target_properties(soda_common PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  # Never a unity build (the ci and asan presets ask for one): each engine file
  # stays the translation unit its machine code was measured as, and the AVX2
  # files keep their own XXH_VECTOR and target attributes.
  UNITY_BUILD OFF)
# Every function starts a cache line: each object's code then sits at the same
# offset within cache lines wherever it is linked. At the default 16 bytes the
# module's copy sat 16 bytes off soda_bench's, and the same instructions ran
# about 3 % slower there (docs/evolve.md, Figures). Padding between functions
# is never executed and changes no bits.
target_compile_options(soda_common PRIVATE -falign-functions=64)
set(soda_linker_is_shared
  "$<IN_LIST:$<TARGET_PROPERTY:TYPE>,SHARED_LIBRARY;MODULE_LIBRARY>")
target_include_directories(soda_common PUBLIC include PRIVATE src ${XXHASH_INCLUDE_DIRS})
target_link_libraries(soda_common
  PUBLIC tl::expected Threads::Threads
  PRIVATE soda_warnings
          "$<IF:${soda_linker_is_shared},pugixml::shared,pugixml::static>"
          "$<IF:${soda_linker_is_shared},PkgConfig::XXHASH,${XXHASH_STATIC}>")
