# Project-wide compile options. -ffp-contract=off is part of the engine's
# determinism contract (docs/determinism in README): never remove it.
add_compile_options(-ffp-contract=off -fno-fast-math)
add_library(soda_warnings INTERFACE)
target_compile_options(soda_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(SODA_WERROR)
  target_compile_options(soda_warnings INTERFACE -Werror)
endif()
if(SODA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
