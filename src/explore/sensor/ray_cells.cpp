#include "explore/sensor/ray_cells.h"

#include <algorithm>

namespace explore {

RayCells::RayCells(const std::vector<std::uint32_t>& cells, const std::vector<std::uint32_t>& ray_begin) {
  Builder b;
  for (std::size_t r = 0; r + 1 < ray_begin.size(); ++r) {
    b.begin_ray();
    for (std::uint32_t i = ray_begin[r]; i < ray_begin[r + 1]; ++i) b.push(cells[i]);
  }
  *this = b.finish();
}

std::uint32_t RayCells::at(std::size_t position) const {
  // The last ray that begins at or before `position` holds it (empty rays before it begin there too).
  const auto r = static_cast<std::size_t>(
      std::upper_bound(ray_begin_.begin(), ray_begin_.end() - 1, static_cast<std::uint32_t>(position)) -
      ray_begin_.begin() - 1);
  return visit([&](const auto& rays) {
    std::uint32_t c = rays.first(r);
    for (std::uint32_t i = begin(r); i < position;) c = rays.next(c, ++i);
    return c;
  });
}

std::vector<std::uint32_t> RayCells::decoded() const {
  std::vector<std::uint32_t> out;
  out.reserve(size());
  for (std::size_t r = 0; r < ray_count(); ++r) for_each_cell(r, [&](std::uint32_t c) { out.push_back(c); });
  return out;
}

std::size_t RayCells::heap_bytes() const {
  return (ray_begin_.capacity() + first_.capacity() + lead_.capacity() + steps_.capacity() + plain_.capacity()) *
             sizeof(std::uint32_t) +
         codes_.capacity();
}

std::uint32_t RayCells::Builder::begin_ray() {
  ray_empty_ = true;
  out_.ray_begin_.push_back(size());
  if (out_.coded_) {
    out_.first_.push_back(0);
    out_.lead_.push_back(0);
  }
  return size();
}

void RayCells::Builder::push_new(std::uint32_t cell) {
  if (out_.coded_) {
    std::size_t code = 0;
    if (ray_empty_) {
      out_.first_.back() = cell;
    } else {
      const std::uint32_t step = cell - last_;
      code = static_cast<std::size_t>(std::find(out_.steps_.begin(), out_.steps_.end(), step) - out_.steps_.begin());
      if (code == out_.steps_.size()) {
        if (code > UINT8_MAX) {
          switch_to_plain();
          out_.plain_.push_back(cell);
          return;
        }
        out_.steps_.push_back(step);
      }
    }
    // The lead cell is the last one pushed within kLead of the ray's first.
    if (size() - out_.ray_begin_.back() <= kLead) out_.lead_.back() = cell;
    out_.codes_.push_back(static_cast<std::uint8_t>(code));
  } else {
    out_.plain_.push_back(cell);
  }
  ray_empty_ = false;
  last_ = cell;
}

void RayCells::Builder::push_ray(const std::uint32_t* cells, const std::uint32_t* dirs, std::size_t n) {
  if (n == 0) return;
  bool known = out_.coded_ && ray_empty_;
  for (std::size_t i = 1; i < n && known; ++i)
    known = dirs[i] < direction_code_.size() && direction_code_[dirs[i]] >= 0;
  if (!known) {  // a first ray, a new direction or the plain form: cell by cell
    for (std::size_t i = 0; i < n; ++i) push(cells[i], i == 0 ? -1 : static_cast<int>(dirs[i]));
    return;
  }
  const std::array<int, 6> code_of = direction_code_;  // a local copy: the loop below reads no member
  out_.first_.back() = cells[0];
  out_.lead_.back() = cells[std::min<std::size_t>(kLead, n - 1)];
  const std::size_t at = out_.codes_.size();
  out_.codes_.resize(at + n);
  std::uint8_t* codes = out_.codes_.data() + at;
  codes[0] = 0;  // a ray's first cell has code 0, as push gives it
  for (std::size_t i = 1; i < n; ++i) codes[i] = static_cast<std::uint8_t>(code_of[dirs[i]]);
  ray_empty_ = false;
  last_ = cells[n - 1];
}

void RayCells::Builder::switch_to_plain() {
  // One form per view keeps the walks free of per-cell branches.
  std::vector<std::uint32_t>& plain = out_.plain_;
  plain.reserve(out_.codes_.size() + 1);
  std::size_t r = 0;
  std::uint32_t cell = 0;
  for (std::size_t p = 0; p < out_.codes_.size(); ++p) {
    while (r + 1 < out_.ray_begin_.size() && out_.ray_begin_[r + 1] <= p) ++r;
    cell = p == out_.ray_begin_[r] ? out_.first_[r] : cell + out_.steps_[out_.codes_[p]];
    plain.push_back(cell);
  }
  out_.coded_ = false;
  out_.first_ = {};
  out_.lead_ = {};
  out_.steps_ = {};
  out_.codes_ = {};
}

RayCells RayCells::Builder::finish() {
  out_.ray_begin_.push_back(size());
  // The spare positions, and a step for their code 0 (next() past a ray's end reads them).
  if (out_.coded_) {
    out_.codes_.insert(out_.codes_.end(), kSpare, 0);
    if (out_.steps_.empty()) out_.steps_.push_back(0);
  } else {
    out_.plain_.insert(out_.plain_.end(), kSpare, 0);
  }
  out_.ray_begin_.shrink_to_fit();
  out_.first_.shrink_to_fit();
  out_.lead_.shrink_to_fit();
  out_.steps_.shrink_to_fit();
  out_.codes_.shrink_to_fit();
  out_.plain_.shrink_to_fit();
  RayCells out = std::move(out_);
  *this = Builder();
  return out;
}

}  // namespace explore
