// One deliberate error per build (CANARY_*), each of a kind AddressSanitizer or
// UndefinedBehaviorSanitizer reports; the test expects the report. `volatile` keeps the
// optimizer from removing the error.
#include <cstdio>
#include <cstdlib>
#include <vector>

#if defined(CANARY_leak)
void* volatile sink = nullptr;
// The only pointer to the block lives in `sink` and is overwritten: nothing references it at exit.
__attribute__((noinline)) void lose_a_block(int n) {
  sink = new int[n];
  sink = nullptr;
}
#endif

int main(int argc, char**) {
  volatile int index = 3 + argc;  // 4: one past the end of a vector of 4
#if defined(CANARY_heap_overflow)
  std::vector<int> v(4);
  v.data()[index] = 1;
  std::printf("%d\n", v[0]);
#elif defined(CANARY_use_after_free)
  int* p = new int[4];
  delete[] p;
  p[index - 4] = 1;
#elif defined(CANARY_signed_overflow)
  volatile int big = 2147483647;
  const int sum = big + index;
  std::printf("%d\n", sum);
#elif defined(CANARY_leak)
  lose_a_block(index * 1000);
#endif
  return EXIT_SUCCESS;
}
