#pragma once
// Four doubles in one AVX2 register (or a plain array): the lanes the ARAP kernels work on, either four
// right-hand sides of one row (x, y, z, padding) or one quantity of four vertices.
// Every operation rounds as its scalar counterpart (fma: once), so both variants give the same bits.
//
// Two variants of the same interface: `simd::avx2` (AVX2 + FMA intrinsics) and `simd::portable` (arrays;
// std::fma). The build is portable (x86-64 baseline, or any other architecture), so on x86-64 with GCC the
// AVX2 variant is compiled inside a `#pragma GCC target("avx2,fma")` region and a kernel that uses it is
// compiled twice (`ZOO_SIMD_DISPATCH`): once for the baseline and once, between ZOO_AVX2_BEGIN and
// ZOO_AVX2_END, for AVX2 + FMA; `avx2_available()` picks one at run time (docs/architecture.md, "Portable
// binaries"). A build for x86-64-v3 (`-DZOO_NATIVE=ON`) has only the AVX2 variant: `simd::native`.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define ZOO_SIMD_HAVE_AVX2 1
#if defined(__AVX2__) && defined(__FMA__)
#define ZOO_SIMD_DISPATCH 0  // the whole translation unit is compiled for AVX2 + FMA
#else
#define ZOO_SIMD_DISPATCH 1  // AVX2 + FMA kernels beside the baseline ones, chosen at run time
#endif
#elif defined(__AVX2__) && defined(__FMA__)  // another compiler told to target AVX2 + FMA
#include <immintrin.h>
#define ZOO_SIMD_HAVE_AVX2 1
#define ZOO_SIMD_DISPATCH 0
#else
#define ZOO_SIMD_HAVE_AVX2 0
#define ZOO_SIMD_DISPATCH 0
#endif

#if ZOO_SIMD_DISPATCH
// Functions defined in between are compiled for AVX2 + FMA. Only the ISA changes (not -march), so GCC may
// still inline the baseline inline functions (Eigen's, the standard library's) into them, compiling them
// for AVX2 there; their out-of-line copies stay baseline, so no AVX2 code can leak into a baseline caller.
#define ZOO_AVX2_BEGIN _Pragma("GCC push_options") _Pragma("GCC target(\"avx2,fma\")")
#define ZOO_AVX2_END _Pragma("GCC pop_options")
#endif

#if ZOO_SIMD_HAVE_AVX2
#if ZOO_SIMD_DISPATCH
ZOO_AVX2_BEGIN
#endif
namespace zoo::simd::avx2 {
struct D4 {
  __m256d v;
};
struct M4 {  // a lane mask: all ones or all zeros per lane
  __m256d v;
};
inline D4 load(const double* p) { return {_mm256_loadu_pd(p)}; }
inline void store(double* p, D4 a) { _mm256_storeu_pd(p, a.v); }
inline D4 set1(double a) { return {_mm256_set1_pd(a)}; }
inline D4 set(double a, double b, double c, double d) { return {_mm256_setr_pd(a, b, c, d)}; }
inline D4 zero() { return {_mm256_setzero_pd()}; }
inline D4 operator+(D4 a, D4 b) { return {_mm256_add_pd(a.v, b.v)}; }
inline D4 operator-(D4 a, D4 b) { return {_mm256_sub_pd(a.v, b.v)}; }
inline D4 operator*(D4 a, D4 b) { return {_mm256_mul_pd(a.v, b.v)}; }
inline D4 operator/(D4 a, D4 b) { return {_mm256_div_pd(a.v, b.v)}; }
inline D4 fmadd(D4 a, D4 b, D4 c) { return {_mm256_fmadd_pd(a.v, b.v, c.v)}; }    // a b + c
inline D4 fnmadd(D4 a, D4 b, D4 c) { return {_mm256_fnmadd_pd(a.v, b.v, c.v)}; }  // c − a b
inline D4 sqrt(D4 a) { return {_mm256_sqrt_pd(a.v)}; }
inline D4 abs(D4 a) { return {_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)}; }
inline M4 operator>(D4 a, D4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }  // false if either is NaN
inline M4 operator<(D4 a, D4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
inline M4 operator<=(D4 a, D4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)}; }
inline M4 operator&(M4 a, M4 b) { return {_mm256_and_pd(a.v, b.v)}; }
inline M4 operator|(M4 a, M4 b) { return {_mm256_or_pd(a.v, b.v)}; }
inline M4 andnot(M4 a, M4 b) { return {_mm256_andnot_pd(b.v, a.v)}; }             // a and not b
inline D4 select(M4 m, D4 a, D4 b) { return {_mm256_blendv_pd(b.v, a.v, m.v)}; }  // m ? a : b
inline int bits(M4 m) { return _mm256_movemask_pd(m.v); }                         // bit l set: lane l
inline M4 all_lanes() { return {_mm256_castsi256_pd(_mm256_set1_epi64x(-1))}; }
}  // namespace zoo::simd::avx2
#if ZOO_SIMD_DISPATCH
ZOO_AVX2_END
#endif
#endif

namespace zoo::simd::portable {
struct D4 {
  double v[4];
};
struct M4 {
  bool v[4];
};
inline D4 load(const double* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline void store(double* p, D4 a) {
  for (int l = 0; l < 4; ++l) p[l] = a.v[l];
}
inline D4 set1(double a) { return {{a, a, a, a}}; }
inline D4 set(double a, double b, double c, double d) { return {{a, b, c, d}}; }
inline D4 zero() { return set1(0.0); }
#define ZOO_SIMD_LANEWISE(expr)                \
  D4 r;                                        \
  for (int l = 0; l < 4; ++l) r.v[l] = (expr); \
  return r
#define ZOO_SIMD_MASKWISE(expr)                \
  M4 r;                                        \
  for (int l = 0; l < 4; ++l) r.v[l] = (expr); \
  return r
inline D4 operator+(D4 a, D4 b) { ZOO_SIMD_LANEWISE(a.v[l] + b.v[l]); }
inline D4 operator-(D4 a, D4 b) { ZOO_SIMD_LANEWISE(a.v[l] - b.v[l]); }
inline D4 operator*(D4 a, D4 b) { ZOO_SIMD_LANEWISE(a.v[l] * b.v[l]); }
inline D4 operator/(D4 a, D4 b) { ZOO_SIMD_LANEWISE(a.v[l] / b.v[l]); }
inline D4 fmadd(D4 a, D4 b, D4 c) { ZOO_SIMD_LANEWISE(std::fma(a.v[l], b.v[l], c.v[l])); }
inline D4 fnmadd(D4 a, D4 b, D4 c) { ZOO_SIMD_LANEWISE(std::fma(-a.v[l], b.v[l], c.v[l])); }
inline D4 sqrt(D4 a) { ZOO_SIMD_LANEWISE(std::sqrt(a.v[l])); }
inline D4 abs(D4 a) { ZOO_SIMD_LANEWISE(std::fabs(a.v[l])); }
inline M4 operator>(D4 a, D4 b) { ZOO_SIMD_MASKWISE(a.v[l] > b.v[l]); }
inline M4 operator<(D4 a, D4 b) { ZOO_SIMD_MASKWISE(a.v[l] < b.v[l]); }
inline M4 operator<=(D4 a, D4 b) { ZOO_SIMD_MASKWISE(a.v[l] <= b.v[l]); }
inline M4 operator&(M4 a, M4 b) { ZOO_SIMD_MASKWISE(a.v[l] && b.v[l]); }
inline M4 operator|(M4 a, M4 b) { ZOO_SIMD_MASKWISE(a.v[l] || b.v[l]); }
inline M4 andnot(M4 a, M4 b) { ZOO_SIMD_MASKWISE(a.v[l] && !b.v[l]); }
inline D4 select(M4 m, D4 a, D4 b) { ZOO_SIMD_LANEWISE(m.v[l] ? a.v[l] : b.v[l]); }
inline int bits(M4 m) { return m.v[0] | m.v[1] << 1 | m.v[2] << 2 | m.v[3] << 3; }
inline M4 all_lanes() { return {{true, true, true, true}}; }
#undef ZOO_SIMD_LANEWISE
#undef ZOO_SIMD_MASKWISE
}  // namespace zoo::simd::portable

namespace zoo::simd {

#if ZOO_SIMD_HAVE_AVX2 && !ZOO_SIMD_DISPATCH
namespace native = avx2;  // what this translation unit's own flags run
#else
namespace native = portable;
#endif

/// Whether this CPU (and its OS) runs AVX2 + FMA code: the dispatched kernels' choice, made once.
/// The environment variable ZOO_SIMD=portable forces the baseline kernels (to compare them).
inline bool avx2_available() {
#if ZOO_SIMD_DISPATCH
  static const bool available = [] {
    const char* force = std::getenv("ZOO_SIMD");
    if (force && std::string_view(force) == "portable") return false;
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return available;
#else
  return ZOO_SIMD_HAVE_AVX2 != 0;
#endif
}

}  // namespace zoo::simd

/// `ZOO_SIMD_CALL(base, avx2, f(args))`: calls base::f(args) or, where the CPU runs it, avx2::f(args).
#if ZOO_SIMD_DISPATCH
#define ZOO_SIMD_CALL(base, avx2_ns, call) (::zoo::simd::avx2_available() ? avx2_ns::call : base::call)
#else
#define ZOO_SIMD_CALL(base, avx2_ns, call) (base::call)
#endif
