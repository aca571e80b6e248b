// A binary that does contain SSE2 (compiled with -msse2): deploy_no_sse2_finds_sse2 runs
// no_sse2.sh on it and must see it fail, so the check on runswift and libagent.so can fail.
#include <emmintrin.h>

#include <cstdio>

int main(int argc, char**) {
  __m128i v = _mm_set1_epi32(argc);
  v = _mm_add_epi32(v, v);
  std::printf("%d\n", _mm_cvtsi128_si32(v));
  return 0;
}
