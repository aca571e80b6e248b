// Issue 19's evidence for why CrashRecovery.MotionAndPerceptionRecoverFromAnInjectedSignal skips
// under QEMU (tests/core/crash_recovery_test.cpp): does a signal handler's return (sigreturn)
// leave a thread on its own thread-locals? A kernel says yes (it keeps each thread's TLS
// descriptors its own); qemu-i386 7.2 user-mode says no: one GDT for all threads, %gs reloaded
// from it at sigreturn, so the thread continues on the TLS of the thread created last.
//   gcc -m32 -O1 -pthread tests/deploy/tls_after_signal.c -o /tmp/t32 && /tmp/t32   (QEMU here)
//   gcc -O1 -pthread tests/deploy/tls_after_signal.c -o /tmp/t64 && /tmp/t64        (native)
// Exit status 0: the thread kept its own TLS; 1: it came back on another thread's.
#include <pthread.h>
#include <signal.h>
#include <stdio.h>

static __thread int mark = 0;
static pthread_barrier_t created, done;

static void handler(int sig) { (void)sig; }

static void* later(void* arg) {
  (void)arg;
  mark = 2;
  pthread_barrier_wait(&created);
  pthread_barrier_wait(&done);
  return 0;
}

static void* first(void* arg) {
  mark = 1;
  pthread_t t;
  pthread_create(&t, 0, later, 0);  // a thread created after this one
  pthread_barrier_wait(&created);
  pthread_kill(pthread_self(), SIGUSR1);  // the handler runs and returns: sigreturn
  *(int*)arg = mark;
  pthread_barrier_wait(&done);
  pthread_join(t, 0);
  return 0;
}

int main(void) {
  signal(SIGUSR1, handler);
  pthread_barrier_init(&created, 0, 2);
  pthread_barrier_init(&done, 0, 2);
  int seen = 0;
  pthread_t a;
  pthread_create(&a, 0, first, &seen);
  pthread_join(a, 0);
  printf("after its signal handler returned, the thread's __thread variable reads %d: %s\n", seen,
         seen == 1 ? "its own TLS" : "ANOTHER THREAD'S TLS");
  return seen == 1 ? 0 : 1;
}
