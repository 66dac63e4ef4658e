// The sodasumo executable: argv in, exit code out; everything else is in
// sodasumo_cli_lib (cli.hpp).
//
// Start-up is a large part of a short `sodasumo bout` on a VM where every page
// fault costs microseconds. Loading a model allocates a few buffers of the
// file's size (up to 1 MiB), and glibc would map each one above 128 KiB
// afresh and unmap it when freed, so the next one faults its pages in again.
// Served from the heap and not trimmed, the freed pages are reused instead.
#include <malloc.h>

#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) {
  constexpr int buffer_bytes = 16 << 20;
  mallopt(M_MMAP_THRESHOLD, buffer_bytes);
  mallopt(M_TRIM_THRESHOLD, buffer_bytes);
  return soda::cli::run(argc, argv, std::cout, std::cerr);
}
