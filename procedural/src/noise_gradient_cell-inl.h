// Internal: 3D gradient noise for a block of lanes that all lie in one lattice cell (the
// common case when a batch walks a texture: at 1024 px and 64 cells per unit a cell is 16
// pixels wide). The corner hashes and gradients are then the same for every lane, so they are
// computed once in scalar code and the vector work is the per-lane fraction, fade, dot and
// blend. Axes that hold one number in every lane (y and z along a row of a texture on a plane)
// are scalars throughout; when both y and z do, the whole y-z blend of each x side is a scalar
// too (see noise_gradient_sides-inl.h), and a lane costs its x fraction, fade and one lerp. Every
// lane gets the same bits as GradientBasis<3>::Eval gives it. Per-target header.

#if defined(TEXGEN_NOISE_GRADIENT_CELL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_GRADIENT_CELL_INL_H_
#undef TEXGEN_NOISE_GRADIENT_CELL_INL_H_
#else
#define TEXGEN_NOISE_GRADIENT_CELL_INL_H_
#endif

#include <bit>
#include <cmath>
#include <cstdint>

#include "noise_gradient_sides-inl.h"
#include "noise_lattice-inl.h"
#include "noise_plan.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// Perlin's reference 3D gradients (12 edges of the cube padded to 16), indexed by h.
alignas(64) inline constexpr float kGradient3X[16] = {1, -1, 1, -1, 1, -1, 1,  -1,
                                                      0, 0,  0, 0,  1, 0,  -1, 0};
alignas(64) inline constexpr float kGradient3Y[16] = {1, 1,  -1, -1, 0, 0,  0, 0,
                                                      1, -1, 1,  -1, 1, -1, 1, -1};
alignas(64) inline constexpr float kGradient3Z[16] = {0, 0, 0,  0,  1, 1, -1, -1,
                                                      1, 1, -1, -1, 0, 1, 0,  -1};

/// Byte stride between the product vectors of GradientInOneCell (at least one vector).
inline constexpr std::size_t kProductStride = HWY_MAX_BYTES;

/// Which product a gradient component c in {+1, -1, 0} makes with an offset o (o, -o or 0 o),
/// as a byte offset into that axis' three product vectors. Indexed by Perlin's gradient number
/// (top 4 hash bits), per axis.
struct GradientProducts {
  std::uint16_t offset[3];  ///< byte offset of the product vector
  std::uint8_t code[3];     ///< 0: +1, 1: -1, 2: 0
};
inline constexpr std::uint8_t ProductCode(float component) {
  return component > 0.0f ? 0 : (component < 0.0f ? 1 : 2);
}
inline constexpr std::uint16_t ProductOffset(float component) {
  return static_cast<std::uint16_t>(ProductCode(component) * kProductStride);
}
inline constexpr GradientProducts ProductOffsets(int h) {
  return {
      {ProductOffset(kGradient3X[h]), ProductOffset(kGradient3Y[h]), ProductOffset(kGradient3Z[h])},
      {ProductCode(kGradient3X[h]), ProductCode(kGradient3Y[h]), ProductCode(kGradient3Z[h])}};
}
inline constexpr GradientProducts kGradient3Products[16] = {
    ProductOffsets(0),  ProductOffsets(1),  ProductOffsets(2),  ProductOffsets(3),
    ProductOffsets(4),  ProductOffsets(5),  ProductOffsets(6),  ProductOffsets(7),
    ProductOffsets(8),  ProductOffsets(9),  ProductOffsets(10), ProductOffsets(11),
    ProductOffsets(12), ProductOffsets(13), ProductOffsets(14), ProductOffsets(15)};

/// The product vector `offset` bytes into `first` (an offset from kGradient3Products).
template <class DF>
HWY_INLINE VF<DF> LoadProduct(DF df, const unsigned char* first, std::uint16_t offset) {
  return hn::Load(df, reinterpret_cast<const float*>(first + offset));
}

/// The two lattice keys of one axis for the lower index `f` (an exact integer, |f| < 2^51),
/// exactly as SplitAxis computes them in every lane (aperiodic axes).
struct CellAxisKeys {
  std::uint32_t k0, k1;
};
inline CellAxisKeys ScalarAxisKeys(double f, std::size_t axis, std::uint32_t base) {
  const auto bits = std::bit_cast<std::uint64_t>(f + kMagic);
  const auto low = static_cast<std::uint32_t>(bits);
  const auto high = static_cast<std::uint32_t>(bits >> 32);
  CellAxisKeys keys;
  keys.k0 = low * kPrimeLow[axis] + high * kPrimeHigh[axis] + base;
  keys.k1 = keys.k0 + kPrimeLow[axis] + (low == 0xFFFFFFFFu ? kPrimeHigh[axis] : 0u);
  return keys;
}

/// Fade() of one number, with the same operations in the same order (the same bits).
inline float FadeOf(float t, float t_minus_one) {
  const float w = t_minus_one;
  const float inner = 1.0f - w * (3.0f - 6.0f * w);
  return t * t * t * inner;
}

/// What the lane-uniform kernel (GradientInUniformCell) reads of a cell, together in a few
/// cache lines.
struct UniformCell {
  double cell_x;                ///< floor of lane 0's x lattice coordinate
  bool in_cell;                 ///< the y and z fractions are below 1 (not rounded up)
  GradientSide<float> side[2];  ///< the y-z blends of the lower and upper x side
};

/// What one octave's lattice cell gives every lane of a block, from lane 0 alone: computed in
/// scalar code for all octaves before any vector work, so the vector pass does not wait on it.
struct CellCorners {
  double cell[3];           ///< floor of lane 0's lattice coordinate, per axis
  double q0[3];             ///< lane 0's lattice coordinate (what the rest was found from)
  std::uint64_t yz_epoch;   ///< FindUniformCell: the row epoch its y and z were found in
  int uniform_axes;         ///< LaneUniformAxes bits it was found for; -1: nothing yet
  int gradient[8];          ///< Perlin's gradient number of each corner
  float fraction[3];        ///< lane 0's fraction (used on lane-uniform axes)
  float fade[3];            ///< its fade
  float products[3][2][3];  ///< [axis][offset t, t - 1][times +1, -1, 0]
  bool in_cell;             ///< the lane-uniform fractions are below 1 (not rounded up)
  // When y and z are both lane-uniform (FindUniformCell), only these and the y and z fields
  // above hold (not gradient[]):
  std::uint32_t yz_key[4];   ///< XOR of the y and z keys of corner j (y bit + 2 z bit) of a side
  float yz_dot[4][16];       ///< y-z part of corner j's dot, per gradient number
  float fade_derivative[3];  ///< FadeDerivative of the lane-uniform fractions
  bool with_gradient;        ///< uniform.side[] has its derivatives
  UniformCell uniform;       ///< what GradientInUniformCell reads
};

/// Whether `known` (found by FindCellCorners for the same octave) also holds for lattice
/// coordinates q0: the same cell, and the same coordinate on every lane-uniform axis.
HWY_INLINE bool SameCellCorners(const CellCorners& known, const double* q0, int uniform_axes) {
  if (known.uniform_axes != uniform_axes) return false;
  for (int a = 0; a < 3; ++a) {
    const bool same =
        (uniform_axes & (1 << a)) ? q0[a] == known.q0[a] : std::floor(q0[a]) == known.cell[a];
    if (!same) return false;
  }
  return true;
}

/// A CellCorners::yz_epoch that no row epoch equals.
inline constexpr std::uint64_t kNoRowEpoch = ~std::uint64_t{0};

/// Bits of LaneUniformAxes when y and z both are lane-uniform.
inline constexpr int kUniformYZ = 6;

/// The y-z blends of the x side whose x key is `x_key`, from the lane-uniform y and z data of
/// `cell`: the operations BlendCorners3 does in every lane, so the same bits.
template <bool kGrad>
HWY_INLINE GradientSide<float> UniformSide(const CellCorners& cell, std::uint32_t x_key) {
  float e[4], gx[4], gy[4], gz[4];
  for (int j = 0; j < 4; ++j) {
    // CornerKeys' XOR and MixCorner's multiply; the gradient number is the top 4 bits.
    const auto h = static_cast<int>(((x_key ^ cell.yz_key[j]) * kHashMultiplier) >> 28);
    e[j] = cell.yz_dot[j][h];
    gx[j] = kGradient3X[h];
    gy[j] = kGradient3Y[h];
    gz[j] = kGradient3Z[h];
  }
  return BlendSide<kGrad>(e, gx, gy, gz, cell.fade[1], cell.fade[2], cell.fade_derivative[1],
                          cell.fade_derivative[2]);
}

/// The fraction, fade and offsets of lattice coordinate q on a lane-uniform axis a of `out`.
HWY_INLINE void FindUniformAxis(double q, int a, CellCorners& out) {
  out.q0[a] = q;
  out.cell[a] = std::floor(q);
  // q - floor(q) is exact in double, as in SplitAxis; only the conversion rounds.
  const float t = static_cast<float>(q - out.cell[a]);
  out.in_cell = out.in_cell && t < 1.0f;  // false for NaN too
  const float offset[2] = {t, t - 1.0f};
  out.fraction[a] = t;
  out.fade[a] = FadeOf(offset[0], offset[1]);
  out.fade_derivative[a] = FadeDerivativeOf(t);
  for (int o = 0; o < 2; ++o) {
    out.products[a][o][0] = offset[o];
    out.products[a][o][1] = -offset[o];
    out.products[a][o][2] = 0.0f * offset[o];
  }
}

/// FindCellCorners when y and z are lane-uniform. Along a row of a texture only the x cell
/// changes, and a step of one cell keeps one side: the upper side of cell X is the lower side of
/// cell X + 1 (the same corners, so the same bits).
template <bool kGrad>
HWY_INLINE void FindUniformCell(const double* p0, double frequency, std::uint32_t octave_key,
                                std::uint64_t row_epoch, CellCorners& out) {
  const double x_cell = std::floor(p0[0] * frequency);
  const bool same_yz = out.yz_epoch == row_epoch && (!kGrad || out.with_gradient);
  UniformCell& cell = out.uniform;
  if (same_yz && x_cell == cell.cell_x) return;
  if (!same_yz) {
    out.uniform_axes = kUniformYZ;
    out.in_cell = true;
    out.with_gradient = kGrad;
    out.yz_epoch = row_epoch;
    FindUniformAxis(p0[1] * frequency, 1, out);
    FindUniformAxis(p0[2] * frequency, 2, out);
    const CellAxisKeys y = ScalarAxisKeys(out.cell[1], 1, 0u);
    const CellAxisKeys z = ScalarAxisKeys(out.cell[2], 2, 0u);
    for (int j = 0; j < 4; ++j) {
      out.yz_key[j] = ((j & 1) ? y.k1 : y.k0) ^ ((j & 2) ? z.k1 : z.k0);
      const float oy = out.products[1][j & 1][0];
      const float oz = out.products[2][j >> 1][0];
      for (int h = 0; h < 16; ++h) out.yz_dot[j][h] = kGradient3Y[h] * oy + kGradient3Z[h] * oz;
    }
  }
  const CellAxisKeys x = ScalarAxisKeys(x_cell, 0, octave_key);
  if (same_yz && x_cell == cell.cell_x + 1.0) {
    cell.side[0] = cell.side[1];
    cell.side[1] = UniformSide<kGrad>(out, x.k1);
  } else if (same_yz && x_cell == cell.cell_x - 1.0) {
    cell.side[1] = cell.side[0];
    cell.side[0] = UniformSide<kGrad>(out, x.k0);
  } else {
    cell.side[0] = UniformSide<kGrad>(out, x.k0);
    cell.side[1] = UniformSide<kGrad>(out, x.k1);
  }
  cell.cell_x = x_cell;
  cell.in_cell = out.in_cell;
}

/// CellCorners of lane 0's position p0 at the octave's frequency (lattice coordinates p0
/// frequency), with the octave's seed key; `uniform_axes` as LaneUniformAxes. Keeps `out` when
/// it already holds (and has the side derivatives, when kGrad asks for them).
template <bool kGrad>
HWY_INLINE void FindCellCorners(const double* p0, double frequency, std::uint32_t octave_key,
                                int uniform_axes, std::uint64_t row_epoch, CellCorners& out) {
  constexpr int kDims = 3;
  if (uniform_axes == kUniformYZ) {
    return FindUniformCell<kGrad>(p0, frequency, octave_key, row_epoch, out);
  }
  const double q0[kDims] = {p0[0] * frequency, p0[1] * frequency, p0[2] * frequency};
  if (SameCellCorners(out, q0, uniform_axes)) return;
  CellAxisKeys axis_keys[kDims];
  out.uniform_axes = uniform_axes;
  out.yz_epoch = kNoRowEpoch;
  out.in_cell = true;
  for (int a = 0; a < kDims; ++a) {
    out.q0[a] = q0[a];
    out.cell[a] = std::floor(q0[a]);
    axis_keys[a] =
        ScalarAxisKeys(out.cell[a], static_cast<std::size_t>(a), a == 0 ? octave_key : 0u);
    if (uniform_axes & (1 << a)) FindUniformAxis(q0[a], a, out);
  }
  // CornerKeys' XOR and MixCorner's multiply; the gradient number is the top 4 bits.
  for (int c = 0; c < 8; ++c) {
    const std::uint32_t key = ((c & 1) ? axis_keys[0].k1 : axis_keys[0].k0) ^
                              ((c & 2) ? axis_keys[1].k1 : axis_keys[1].k0) ^
                              ((c & 4) ? axis_keys[2].k1 : axis_keys[2].k0);
    out.gradient[c] = static_cast<int>((key * kHashMultiplier) >> 28);
  }
}

/// 3D gradient noise (value, and the lattice-coordinate gradient when kGrad) of a block at
/// lattice coordinates q whose lanes all lie in `corners`' cell; false, computing nothing, when
/// some lane does not. Axes y (kUniformY) and z (kUniformZ) hold one number in every lane, so
/// their fractions, fades and products are the scalars of `corners`, broadcast where used.
template <bool kGrad, bool kUniformY, bool kUniformZ, class DF>
HWY_INLINE bool GradientInCellOf(DF df, const CellCorners& corners, const Positions<DF>& q,
                                 VF<DF>& value, VF<DF>* grad) {
  const DD<DF> dd;
  const DU<DF> du;
  constexpr int kDims = 3;
  constexpr int kCorners = 8;
  constexpr bool kUniform[kDims] = {false, kUniformY, kUniformZ};
  if (!corners.in_cell) return false;
  VF<DF> t[kDims];
  auto largest = hn::Zero(du);
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) {
    if (kUniform[a]) {
      t[a] = hn::Set(df, corners.fraction[a]);
      continue;
    }
    // Where floor(q) is the cell, q - cell is SplitAxis' fraction bit for bit.
    const auto f = hn::Set(dd, corners.cell[a]);
    t[a] = DemoteHalves(df, hn::Sub(q.lo[a], f), hn::Sub(q.hi[a], f));
    largest = hn::Max(largest, hn::BitCast(du, t[a]));
  }
  // Every fraction in [0, 1): as unsigned bits below those of 1.0f (negatives, -0 and NaN are
  // above). A fraction rounded up to 1.0f also sends the block to the general kernel.
  if (!hn::AllTrue(du, hn::Lt(largest, hn::Set(du, 0x3F800000u)))) return false;

  // products[a][o][k]: offset o (0: t, 1: t - 1) of axis a (y or z) times +1, -1 or 0 (k = 0,
  // 1, 2), exactly as the general kernel multiplies them; the y-z part of a corner's dot is
  // then one addition.
  constexpr std::size_t kSlot = kProductStride / sizeof(float);
  alignas(64) float products[kDims][2][3][kSlot];
  VF<DF> fade[kDims];
  fade[0] = Fade(df, t[0], hn::Sub(t[0], hn::Set(df, 1.0f)));
  const auto zero = hn::Zero(df);
  TEXGEN_NOISE_UNROLL
  for (int a = 1; a < kDims; ++a) {
    if (kUniform[a]) {
      fade[a] = hn::Set(df, corners.fade[a]);
      continue;
    }
    const VF<DF> offset[2] = {t[a], hn::Sub(t[a], hn::Set(df, 1.0f))};
    fade[a] = Fade(df, offset[0], offset[1]);
    TEXGEN_NOISE_UNROLL
    for (int o = 0; o < 2; ++o) {
      hn::Store(offset[o], df, products[a][o][0]);
      hn::Store(hn::Neg(offset[o]), df, products[a][o][1]);
      hn::Store(hn::Mul(zero, offset[o]), df, products[a][o][2]);
    }
  }
  const auto product = [&](int a, int c, const GradientProducts& code) {
    const int o = (c >> a) & 1;
    if (kUniform[a]) return hn::Set(df, corners.products[a][o][code.code[a]]);
    return LoadProduct(df, reinterpret_cast<const unsigned char*>(products[a][o][0]),
                       code.offset[a]);
  };
  VF<DF> e[kCorners];
  VF<DF> g[kDims][kCorners];
  TEXGEN_NOISE_UNROLL
  for (int c = 0; c < kCorners; ++c) {
    const int h = corners.gradient[c];
    const GradientProducts& code = kGradient3Products[h];
    e[c] = hn::Add(product(1, c, code), product(2, c, code));
    g[0][c] = hn::Set(df, kGradient3X[h]);
    g[1][c] = hn::Set(df, kGradient3Y[h]);
    g[2][c] = hn::Set(df, kGradient3Z[h]);
  }
  BlendCorners3<kGrad>(df, e, g, t, fade, value, grad);
  return true;
}

/// GradientInCellOf for a block whose y and z are lane-uniform, from what `cell` holds of its
/// cell (FindUniformCell of lane 0); false, computing nothing, when some lane's x is outside.
template <bool kGrad, class DF>
HWY_INLINE bool GradientInUniformCell(DF df, const UniformCell& cell, const Positions<DF>& q,
                                      VF<DF>& value, VF<DF>* grad) {
  const DD<DF> dd;
  const DU<DF> du;
  if (!cell.in_cell) return false;
  // Where floor(q) is the cell, q - cell is SplitAxis' fraction bit for bit; every fraction in
  // [0, 1) as unsigned bits below those of 1.0f (negatives, -0 and NaN are above).
  const auto f = hn::Set(dd, cell.cell_x);
  const auto t = DemoteHalves(df, hn::Sub(q.lo[0], f), hn::Sub(q.hi[0], f));
  if (!hn::AllTrue(du, hn::Lt(hn::BitCast(du, t), hn::Set(du, 0x3F800000u)))) return false;
  const auto t_minus_one = hn::Sub(t, hn::Set(df, 1.0f));
  CombineSides<kGrad>(df, BroadcastSide<kGrad>(df, cell.side[0]),
                      BroadcastSide<kGrad>(df, cell.side[1]), t, t_minus_one,
                      Fade(df, t, t_minus_one), value, grad);
  return true;
}

/// GradientInCellOf for the lane-uniform axes `uniform_axes` (LaneUniformAxes' bits).
template <bool kGrad, class DF>
HWY_INLINE bool GradientInCell(DF df, const CellCorners& corners, int uniform_axes,
                               const Positions<DF>& q, VF<DF>& value, VF<DF>* grad) {
  switch (uniform_axes) {
    case 0:
      return GradientInCellOf<kGrad, false, false>(df, corners, q, value, grad);
    case 2:
      return GradientInCellOf<kGrad, true, false>(df, corners, q, value, grad);
    case 4:
      return GradientInCellOf<kGrad, false, true>(df, corners, q, value, grad);
    default:
      return GradientInUniformCell<kGrad>(df, corners.uniform, q, value, grad);
  }
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
