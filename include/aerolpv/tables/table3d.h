// SPDX-License-Identifier: Apache-2.0
/// @file
/// A three-dimensional table: 2-D tables (rows x columns) stacked at the
/// breakpoints of a third variable, linear between the layers and held at the
/// end layers, as JSBSim's `<table>` with `lookup="table"` defines it.
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "aerolpv/tables/table.h"

namespace aerolpv {

/// w(r, c, s): the layer 2-D tables interpolated at (r, c), then linearly (or
/// monotone-cubic) along s. Every layer has its own row and column axes.
class Table3D {
 public:
  Table3D() = default;
  /// `layers[k]` is the table at `layer_axis.breakpoints[k]`; the sizes must
  /// agree (checked by the reader that builds it).
  Table3D(std::string name, Axis layer_axis, std::vector<Table2D> layers)
      : name_(std::move(name)), s_(std::move(layer_axis)), layers_(std::move(layers)) {}

  const std::string& name() const { return name_; }
  const Axis& layer_axis() const { return s_; }
  const std::vector<Table2D>& layers() const { return layers_; }

  template <class T>
  T operator()(const T& r, const T& c, const T& s, LookupCounter* counter = nullptr,
               Interpolation method = Interpolation::kLinear) const {
    const Axis::Segment ss = s_.find(value_of(s));
    if (counter) {
      if (ss.below || ss.above) counter->record_3d(*this, value_of(s));
      detail::note_kink(*counter, name_, s_, s, method);
    }
    if (layers_.size() == 1) return layers_[0](r, c, counter, method);
    const T t = detail::segment_weight(s_, ss, s);
    if (method == Interpolation::kMonotoneCubic) {
      const int n = static_cast<int>(layers_.size());
      const int lo = std::max(0, ss.index - 1);
      const int hi = std::min(n - 1, ss.index + 2);
      std::vector<T> at_layers;
      at_layers.reserve(static_cast<size_t>(hi - lo + 1));
      for (int k = lo; k <= hi; ++k) at_layers.push_back(layers_[static_cast<size_t>(k)](r, c, counter, method));
      return detail::cubic_segment(s_.breakpoints, n, ss.index,
                                   [&at_layers, lo](int k) -> const T& { return at_layers[static_cast<size_t>(k - lo)]; },
                                   t);
    }
    const size_t k0 = static_cast<size_t>(ss.index);
    const T w0 = layers_[k0](r, c, counter, method);
    const T w1 = layers_[k0 + 1](r, c, counter, method);
    return detail::lerp(w0, w1, t);
  }

 private:
  std::string name_;
  Axis s_;
  std::vector<Table2D> layers_;
};

}  // namespace aerolpv
