#pragma once
// The rows a lattice's points share (WaveField::ExpandBandInTimeOnLattice and
// ExpandToFirstOrderInTimeOnLattice, the hull pressure's reuse cells): per wave component, the phasors
// and decays at each coordinate of the lattice, so that a sum at a lattice point takes no sin, cos or
// exp of its own.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "vesselsim/hydro/geometry.hpp"

namespace vesselsim::hydro {

// A point of a space-time lattice: p = lattice * index[0..2] and t0 = interval * index[3] (the hull
// pressure's reuse cells, hull_pressure.hpp). The rows (LatticeRows) are computed from the index
// alone; p_N and t0 are the expansion's origin and time.
struct LatticePoint {
  Vec3 p_N = Vec3::Zero();
  double t0 = 0;
  std::array<std::int64_t, 4> index{};
  double lattice = 0, interval = 0;  // [m], [s]
};

// Rows of a field's per-component factors at the coordinates of a lattice's points, one row per
// coordinate along each of its four axes (x, y, t, z), so that the lattice's points share them
// (WaveField::ExpandBandInTimeOnLattice, ExpandToFirstOrderInTimeOnLattice). Direct-mapped by index
// and tagged with it, each row computed from its index alone: a row held is the row computing it
// afresh would give, so what the cache holds never changes a result. Rows are allocated on first use
// and written only when needed. One per thread.
class LatticeRows {
 public:
  LatticeRows() = default;
  // A copy starts empty: it is a memo, so that changes no result.
  LatticeRows(const LatticeRows& o) noexcept : span_(o.span_) {}
  LatticeRows& operator=(const LatticeRows& o) {
    span_ = o.span_;
    Reset({});
    return *this;
  }
  // Slots for at least `points` consecutive indices along each spatial axis (up to kMaxSlots): the
  // user's extent over the lattice's spacing, so that its rows do not evict each other (the time axis
  // takes two: a step's points share one interval). Empties the cache when that changes the slots.
  void SetSpan(std::size_t points) {
    std::size_t slots = 16;
    while (slots < points && slots < kMaxSlots) slots *= 2;
    if (slots != span_) {
      span_ = slots;
      Reset(key_);
    }
  }
  // What the rows are rows of: another key empties the cache first.
  struct Key {
    std::uint64_t field = 0;           // WaveField::Id
    double lattice = 0, interval = 0;  // [m], [s]
    std::size_t width = 0;             // components a row, padded
    bool operator==(const Key&) const = default;
  };
  // Row `index` of `axis` (0 x, 1 y, 2 t: re then im, `key.width` each; 3 z: `key.width`), filled by
  // fill(re, im) unless held (im is null for z).
  template <class Fill>
  const double* Row(const Key& key, int axis, std::int64_t index, const Fill& fill) {
    if (!(key == key_)) Reset(key);
    const std::size_t slots = axis == 2 ? kTimeSlots : span_;
    const std::size_t slot = static_cast<std::size_t>(index) & (slots - 1);
    const std::size_t width = key_.width, stride = axis == 3 ? width : 2 * width;
    Axis& a = axes_[axis];
    if (!a.tags) {
      Axis fresh;  // built whole before it is kept, so that a failed allocation leaves none
      fresh.rows = std::make_unique_for_overwrite<double[]>(slots * stride);
      fresh.tags = std::make_unique<std::int64_t[]>(slots);
      for (std::size_t i = 0; i < slots; ++i) fresh.tags[i] = kNone;
      a = std::move(fresh);
    }
    double* row = a.rows.get() + slot * stride;
    if (a.tags[slot] != index) {
      fill(row, axis == 3 ? nullptr : row + width);
      a.tags[slot] = index;
      ++fills_;
    }
    return row;
  }
  std::size_t Fills() const { return fills_; }  // rows computed so far (diagnostics)

 private:
  static constexpr std::size_t kTimeSlots = 2;
  // 4096 rows of 64 components are 4 MiB an axis; a longer span evicts, which costs only time.
  static constexpr std::size_t kMaxSlots = 4096;
  // No row: an index 9.2e18 lattice points from the origin, which no hull reaches.
  static constexpr std::int64_t kNone = INT64_MIN;
  struct Axis {
    std::unique_ptr<double[]> rows;
    std::unique_ptr<std::int64_t[]> tags;
  };
  void Reset(const Key& key) {
    key_ = key;
    for (Axis& a : axes_) a = Axis{};
  }
  Key key_;
  std::size_t span_ = 1024;  // slots a spatial axis, a power of two
  std::array<Axis, 4> axes_;
  std::size_t fills_ = 0;
};

}  // namespace vesselsim::hydro
