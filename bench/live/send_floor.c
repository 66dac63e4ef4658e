/* The kernel's share of a live fan-out, without a server: one thread sends a
 * `size`-byte message to each of `n` loopback TCP connections 50 times a
 * second for `seconds`, as the server does for n viewers of one bout, and a
 * child process reads them all. It prints the sender's CPU time (utime, stime)
 * as one JSON object. On loopback the sender's send also pays for much of the
 * receiver's TCP input, as the server's does in bench/live/viewers.mjs, so
 * the two are comparable; viewers.mjs runs this beside the server (--floor).
 *
 *   cc -O2 -o send_floor bench/live/send_floor.c && ./send_floor 1000 450 20
 */
#define _GNU_SOURCE
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/epoll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double seconds_of(struct timeval t) { return (double)t.tv_sec + (double)t.tv_usec / 1e6; }

static void read_all(const struct sockaddr_in* at, int n, int seconds) {
  int ep = epoll_create1(0);
  for (int i = 0; i < n; i++) {
    int s = socket(AF_INET, SOCK_STREAM, 0);
    if (s < 0 || connect(s, (const struct sockaddr*)at, sizeof *at) != 0) _exit(1);
    fcntl(s, F_SETFL, O_NONBLOCK);
    struct epoll_event e = {.events = EPOLLIN, .data.fd = s};
    epoll_ctl(ep, EPOLL_CTL_ADD, s, &e);
  }
  static char buf[65536];
  struct epoll_event ev[256];
  const time_t end = time(NULL) + seconds + 3;
  while (time(NULL) < end) {
    int k = epoll_wait(ep, ev, 256, 100);
    for (int i = 0; i < k; i++) {
      while (read(ev[i].data.fd, buf, sizeof buf) > 0) {
      }
    }
  }
  _exit(0);
}

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: send_floor CONNECTIONS MESSAGE_BYTES SECONDS\n");
    return 2;
  }
  const int n = atoi(argv[1]), size = atoi(argv[2]), seconds = atoi(argv[3]);
  int listener = socket(AF_INET, SOCK_STREAM, 0);
  struct sockaddr_in at = {.sin_family = AF_INET, .sin_addr.s_addr = htonl(INADDR_LOOPBACK)};
  socklen_t len = sizeof at;
  if (bind(listener, (struct sockaddr*)&at, sizeof at) != 0 || listen(listener, 4096) != 0 ||
      getsockname(listener, (struct sockaddr*)&at, &len) != 0) {
    perror("send_floor");
    return 1;
  }
  const pid_t reader = fork();
  if (reader == 0) read_all(&at, n, seconds);
  int* fds = calloc((size_t)n, sizeof *fds);
  const int one = 1, send_buffer = 64 * 1024;  /* as the server sets them */
  for (int i = 0; i < n; i++) {
    fds[i] = accept(listener, NULL, NULL);
    setsockopt(fds[i], IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    setsockopt(fds[i], SOL_SOCKET, SO_SNDBUF, &send_buffer, sizeof send_buffer);
  }
  char* message = calloc(1, (size_t)size);
  struct rusage before, after;
  getrusage(RUSAGE_SELF, &before);
  struct timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (int frame = 0; frame < seconds * 50; frame++) {
    for (int i = 0; i < n; i++) send(fds[i], message, (size_t)size, MSG_DONTWAIT | MSG_NOSIGNAL);
    next.tv_nsec += 20000000;
    if (next.tv_nsec >= 1000000000) {
      next.tv_nsec -= 1000000000;
      next.tv_sec++;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, NULL);
  }
  getrusage(RUSAGE_SELF, &after);
  printf("{\"user\": %.4f, \"system\": %.4f, \"seconds\": %d}\n",
         seconds_of(after.ru_utime) - seconds_of(before.ru_utime),
         seconds_of(after.ru_stime) - seconds_of(before.ru_stime), seconds);
  waitpid(reader, NULL, 0);
  return 0;
}
