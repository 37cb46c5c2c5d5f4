#pragma once
// The one place where a resolved contact model picks its kernels: with_kernels(model, f) calls
// f.template operator()<N, D, T>() with the model's sub-models as template arguments, so the
// caller's loops are compiled for that triple (no virtual call, no branch on a role per contact).
// The triples compiled are those of the preset table, each also with its tangential part off
// (a scene without friction); adding a preset compiles its triple. with_normal_kernels does the
// same for the normal law alone (spring and dashpot), for every pair of rows.

#include <cstddef>
#include <stdexcept>
#include <utility>

#include "contact/contact_model_table.h"
#include "contact/normal_force.h"
#include "contact/tangential_kernels.h"

namespace shaker {

namespace kernel_dispatch_detail {

template <std::size_t P>
inline constexpr NormalModel kPresetNormal =
    static_cast<NormalModel>(sub_model_row(Role::Normal, kContactPresets[P].normal).kind);
template <std::size_t P>
inline constexpr DampingModel kPresetDamping =
    static_cast<DampingModel>(sub_model_row(Role::Damping, kContactPresets[P].damping).kind);
template <std::size_t P>
inline constexpr TangentialModel kPresetTangential =
    static_cast<TangentialModel>(sub_model_row(Role::Tangential, kContactPresets[P].tangential).kind);

/// A triple's kernels agree with its rows (the history a kernel keeps is what the row declares).
template <NormalModel N, DampingModel D, TangentialModel T>
constexpr bool consistent() {
  return NormalKernel<N>::kModel == N && DampingKernel<D>::kModel == D && TangentialKernel<T>::kModel == T &&
         TangentialKernel<T>::kHistorySize ==
             sub_model_row(Role::Tangential, static_cast<std::uint8_t>(T)).history_size;
}

template <NormalModel N, DampingModel D, TangentialModel T, class F, class R>
bool try_triple(const ContactModel& m, F& f, R& out) {
  static_assert(consistent<N, D, T>(), "a kernel and its table row disagree");
  if (m.normal != N || m.damping != D || m.tangential != T) return false;
  out = f.template operator()<N, D, T>();
  return true;
}

template <class F, class R, std::size_t... P>
bool try_presets(const ContactModel& m, F& f, R& out, std::index_sequence<P...>) {
  return ((try_triple<kPresetNormal<P>, kPresetDamping<P>, kPresetTangential<P>>(m, f, out) ||
           try_triple<kPresetNormal<P>, kPresetDamping<P>, TangentialModel::None>(m, f, out)) ||
          ...);
}

template <std::size_t I>
inline constexpr SubModel kRow = kSubModels[I];

template <std::size_t I, std::size_t J, class F, class R>
bool try_normal_pair(const ContactModel& m, F& f, R& out) {
  if constexpr (kRow<I>.role == Role::Normal && kRow<J>.role == Role::Damping) {
    constexpr auto N = static_cast<NormalModel>(kRow<I>.kind);
    constexpr auto D = static_cast<DampingModel>(kRow<J>.kind);
    if (m.normal != N || m.damping != D) return false;
    out = f.template operator()<N, D>();
    return true;
  } else {
    return false;
  }
}

template <std::size_t I, class F, class R, std::size_t... J>
bool try_normal_row(const ContactModel& m, F& f, R& out, std::index_sequence<J...>) {
  return (try_normal_pair<I, J>(m, f, out) || ...);
}

template <class F, class R, std::size_t... I>
bool try_normal_rows(const ContactModel& m, F& f, R& out, std::index_sequence<I...>) {
  return (try_normal_row<I>(m, f, out, std::make_index_sequence<kSubModels.size()>{}) || ...);
}

}  // namespace kernel_dispatch_detail

/// f.template operator()<N, D, T>() for the model's triple; f returns a value (the same type for
/// every triple). Throws std::logic_error for a triple that no preset compiles.
template <class F>
auto with_kernels(const ContactModel& m, F&& f) {
  namespace d = kernel_dispatch_detail;
  using R = decltype(f.template operator()<d::kPresetNormal<0>, d::kPresetDamping<0>, d::kPresetTangential<0>>());
  R out{};
  if (!d::try_presets(m, f, out, std::make_index_sequence<kContactPresets.size()>{}))
    throw std::logic_error("contact model \"" + m.name + "\": no compiled kernels for the triple " +
                           std::string(to_string(m.normal)) + " / " + std::string(to_string(m.damping)) + " / " +
                           std::string(to_string(m.tangential)));
  return out;
}

/// f.template operator()<N, D>() for the model's normal and damping sub-models, any pair of rows
/// of the table (the normal law alone is cheap to compile: the calibration's impact integrator).
template <class F>
auto with_normal_kernels(const ContactModel& m, F&& f) {
  namespace d = kernel_dispatch_detail;
  using R = decltype(f.template operator()<d::kPresetNormal<0>, d::kPresetDamping<0>>());
  R out{};
  if (!d::try_normal_rows(m, f, out, std::make_index_sequence<kSubModels.size()>{}))
    throw std::logic_error("contact model \"" + m.name + "\": no normal kernels for its rows");
  return out;
}

/// f.template operator()<B>() with B = `flag`: a run-time switch turned into a template argument.
template <class F>
auto with_flag(bool flag, F&& f) {
  return flag ? f.template operator()<true>() : f.template operator()<false>();
}

}  // namespace shaker
