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

function(soda_engine_library name pugixml_target xxhash_target)
  add_library(${name} STATIC ${SODA_COMMON_SOURCES})
  target_include_directories(${name} PUBLIC include PRIVATE src ${XXHASH_INCLUDE_DIRS})
  target_link_libraries(${name}
    PUBLIC tl::expected Threads::Threads
    PRIVATE soda_warnings ${pugixml_target} ${xxhash_target})
endfunction()

soda_engine_library(soda_common pugixml::static ${XXHASH_STATIC})
# The Python module is a shared object: it needs the engine compiled as
# position-independent code, with hidden symbols so calls inside the engine do
# not go through the PLT; Debian's static pugixml and xxhash are not PIC, so it
# links their shared libraries. A second copy keeps the executables' engine as it was.
if(SODA_BUILD_PYTHON)
  soda_engine_library(soda_common_pic pugixml::shared PkgConfig::XXHASH)
  set_target_properties(soda_common_pic PROPERTIES POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endif()
