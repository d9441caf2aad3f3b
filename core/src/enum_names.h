#pragma once
// Internal: the file and command-line names of the enums, one table each, and lookups in both directions.
// Writers take the name from the table, readers look the value up in it and list the table in their
// message, so a new value is added in one place.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "zoo/animation_clip.h"
#include "zoo/arap_solver.h"
#include "zoo/mesh.h"
#include "zoo/project.h"
#include "zoo/skinning.h"

namespace zoo::detail {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

inline constexpr EnumName<WeightsSource> kWeightsSourceNames[] = {{WeightsSource::BoneHeat, "bone-heat"},
                                                                  {WeightsSource::Imported, "imported"}};
inline constexpr EnumName<ArapEnergy> kArapEnergyNames[] = {{ArapEnergy::Spokes, "spokes"},
                                                            {ArapEnergy::SpokesAndRims, "spokes-and-rims"}};
inline constexpr EnumName<SkinningMethod> kSkinningMethodNames[] = {{SkinningMethod::Linear, "lbs"},
                                                                    {SkinningMethod::DualQuaternion, "dqs"}};
inline constexpr EnumName<UpAxis> kUpAxisNames[] = {{UpAxis::Y, "Y"},     {UpAxis::Z, "Z"}, {UpAxis::NegY, "-Y"},
                                                    {UpAxis::NegZ, "-Z"}, {UpAxis::X, "X"}, {UpAxis::NegX, "-X"}};
inline constexpr EnumName<Interpolation> kInterpolationNames[] = {
    {Interpolation::Constant, "constant"}, {Interpolation::Linear, "linear"}, {Interpolation::Smooth, "smooth"}};
inline constexpr EnumName<HandleType> kHandleTypeNames[] = {{HandleType::Auto, "auto"},
                                                            {HandleType::AutoClamped, "auto-clamped"},
                                                            {HandleType::Vector, "vector"},
                                                            {HandleType::Aligned, "aligned"},
                                                            {HandleType::Free, "free"}};
inline constexpr EnumName<Extrapolation> kExtrapolationNames[] = {{Extrapolation::Constant, "constant"},
                                                                  {Extrapolation::Linear, "linear"},
                                                                  {Extrapolation::Cyclic, "cyclic"},
                                                                  {Extrapolation::CyclicOffset, "cyclic-offset"}};

/// The name of `value` in `table` (the first entry's name if it is missing: tables list every value).
template <class E, std::size_t N>
constexpr const char* enum_name(const EnumName<E> (&table)[N], E value) {
  for (const EnumName<E>& e : table)
    if (e.value == value) return e.name;
  return table[0].name;
}

/// The value named `name` in `table` (exact match), or nullopt.
template <class E, std::size_t N>
constexpr std::optional<E> enum_value(const EnumName<E> (&table)[N], std::string_view name) {
  for (const EnumName<E>& e : table)
    if (name == e.name) return e.value;
  return std::nullopt;
}

/// The names for a message: quoted ("\"lbs\" or \"dqs\"", "\"constant\", \"linear\" or \"smooth\"") or plain
/// and comma-separated ("lbs, dqs").
template <class E, std::size_t N>
std::string enum_names(const EnumName<E> (&table)[N], bool quoted = true) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) s += quoted ? (i + 1 == N ? " or " : ", ") : ", ";
    s += quoted ? "\"" + std::string(table[i].name) + "\"" : std::string(table[i].name);
  }
  return s;
}

}  // namespace zoo::detail
