/* touch_pages [N]: the floor under any `sodasumo` process on this machine.
 *
 * With no argument it does nothing: the cost of starting and ending a static
 * process. With N it also writes one byte to each of N fresh anonymous pages,
 * so that the difference between the two runs is the cost of N page faults,
 * which is what a short process spends most of its time on in a VM that backs
 * guest memory lazily. bench/whole_process.sh builds it statically and times
 * both in the same invocation as the CLI.
 */
#include <stdlib.h>
#include <sys/mman.h>

int main(int argc, char** argv) {
  const long pages = argc > 1 ? atol(argv[1]) : 0;
  if (pages <= 0) return 0;
  const long page = 4096;
  volatile char* p = mmap(NULL, (size_t)(pages * page), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) return 1;
  for (long i = 0; i < pages; ++i) p[i * page] = 1;
  return 0;
}
