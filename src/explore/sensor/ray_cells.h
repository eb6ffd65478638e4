#pragma once
// The cells each ray of a view passes through, in a compact form. A ray's cells come from a grid
// traversal, which steps to a face neighbour each time, so a view takes only a few distinct index
// steps (3D: six, ±1, ±width, ±width·height; 2D: four). After its first cell, each cell of a ray is
// stored as one byte naming its step from the cell before: 1 byte per cell instead of a 4-byte index.
// 3D training keeps 5,400 views of about 555,000 cells each, and their ray cells are most of each view's
// bytes (docs/PERFORMANCE.md, "3D training at the paper's scale").
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace explore {

class RayCells {
 public:
  class Builder;

  /// How far into its ray the lead cell lies (lead_position): the information-gain walk prefetches the
  /// belief this many cells ahead.
  static constexpr std::uint32_t kLead = 24;
  /// Positions past the last ray that next() may be asked for: the walk's next cell (one), and the lead
  /// cursor, which steps on kLead positions past the walk without a check (its cells past a ray's end
  /// are meaningless, and only prefetched).
  static constexpr std::uint32_t kSpare = kLead + 1;

  /// The rays of a view in the compact form. A ray is read from first(r), each next cell from the one
  /// before: cell at position i = next(cell at i − 1, i). next may also be asked for up to kSpare
  /// positions past a ray (its value is then meaningless), so loops need no check.
  class CodedRays {
   public:
    explicit CodedRays(const RayCells& rays)
        : first_(rays.first_.data()),
          lead_(rays.lead_.data()),
          codes_(rays.codes_.data()),
          steps_(rays.steps_.data()) {}
    std::uint32_t first(std::size_t r) const { return first_[r]; }
    /// The cell at lead_position(r).
    std::uint32_t lead(std::size_t r) const { return lead_[r]; }
    std::uint32_t next(std::uint32_t previous, std::uint32_t position) const {
      return previous + steps_[codes_[position]];
    }

   private:
    const std::uint32_t* first_;
    const std::uint32_t* lead_;
    const std::uint8_t* codes_;
    const std::uint32_t* steps_;
  };
  /// The same over plain indices, for a view whose steps do not fit the codes.
  class PlainRays {
   public:
    explicit PlainRays(const RayCells& rays) : rays_(&rays), cells_(rays.plain_.data()) {}
    std::uint32_t first(std::size_t r) const { return cells_[rays_->begin(r)]; }
    std::uint32_t lead(std::size_t r) const { return cells_[rays_->lead_position(r)]; }
    std::uint32_t next(std::uint32_t, std::uint32_t position) const { return cells_[position]; }

   private:
    const RayCells* rays_;
    const std::uint32_t* cells_;
  };

  RayCells() = default;
  /// Rays given as plain lists: ray r is cells[ray_begin[r], ray_begin[r + 1]) (what tests build by hand).
  RayCells(const std::vector<std::uint32_t>& cells, const std::vector<std::uint32_t>& ray_begin);

  /// Cells of all rays together; ray r holds the positions [begin(r), end(r)).
  std::size_t size() const { return ray_begin_.empty() ? 0 : ray_begin_.back(); }
  bool empty() const { return size() == 0; }
  std::size_t ray_count() const { return ray_begin_.empty() ? 0 : ray_begin_.size() - 1; }
  std::uint32_t begin(std::size_t r) const { return ray_begin_[r]; }
  std::uint32_t end(std::size_t r) const { return ray_begin_[r + 1]; }
  /// kLead cells into ray r, or its last cell when it is shorter (its begin when it is empty).
  std::uint32_t lead_position(std::size_t r) const {
    const std::uint32_t b = begin(r), e = end(r);
    return e - b > kLead ? b + kLead : e > b ? e - 1 : b;
  }

  /// Calls f(rays) with CodedRays or PlainRays, whichever form this view has, and returns its result:
  /// f is compiled for both, so a walk over the cells branches once per view, not once per cell.
  template <class F>
  decltype(auto) visit(F&& f) const {
    return coded_ ? f(CodedRays(*this)) : f(PlainRays(*this));
  }
  /// Calls f(cell) for every cell of ray r, in order.
  template <class F>
  void for_each_cell(std::size_t r, F&& f) const {
    visit([&](const auto& rays) {
      std::uint32_t c = rays.first(r);
      for (std::uint32_t i = begin(r), n = end(r); i < n; c = rays.next(c, ++i)) f(c);
    });
  }
  /// Ray r's first cell (0 for an empty ray).
  std::uint32_t first_cell(std::size_t r) const { return coded_ ? first_[r] : plain_[begin(r)]; }
  /// Coded form only: the view's distinct steps (index differences, modulo 2^32) by code, and each
  /// position's code (the step from the cell before; 0 at a ray's first cell).
  const std::vector<std::uint32_t>& steps() const { return steps_; }
  std::uint8_t code(std::size_t position) const { return codes_[position]; }
  /// The cell at `position` (decoded from its ray's start: for tests and tools, not for walks).
  std::uint32_t at(std::size_t position) const;
  /// Every cell, decoded, in order.
  std::vector<std::uint32_t> decoded() const;

  /// Bytes held on the heap (what a view's rays cost in memory).
  std::size_t heap_bytes() const;
  /// Whether the compact form is used (false when the view takes more distinct steps than a byte names).
  bool coded() const { return coded_; }

 private:
  std::vector<std::uint32_t> ray_begin_;  ///< ray r has positions [ray_begin_[r], ray_begin_[r + 1])
  std::vector<std::uint32_t> first_;      ///< per ray: its first cell (0 for an empty ray)
  std::vector<std::uint32_t> lead_;       ///< per ray: its cell at lead_position (0 for an empty ray)
  std::vector<std::uint32_t> steps_;      ///< the view's distinct steps (index differences, modulo 2^32)
  /// Per position: the index into steps_ of the step from the cell before (0 at a ray's first cell),
  /// and kSpare spare positions at the end, for next() past the last ray (kSpare: see there).
  std::vector<std::uint8_t> codes_;
  std::vector<std::uint32_t> plain_;  ///< the plain form: every cell, and the spare positions
  bool coded_ = true;
};

/// Builds a RayCells ray by ray.
class RayCells::Builder {
 public:
  /// Starts the next ray and returns the position of its first cell.
  std::uint32_t begin_ray();
  /// Appends `cell` to the current ray. Inline for the common case (a step the view has taken before):
  /// building a camera view pushes half a million cells.
  void push(std::uint32_t cell) {
    if (out_.coded_ && !ray_empty_) {
      const std::uint32_t step = cell - last_;
      const std::uint32_t* steps = out_.steps_.data();
      const std::size_t n = out_.steps_.size();
      for (std::size_t code = 0; code < n; ++code)
        if (steps[code] == step) return append(cell, static_cast<std::uint8_t>(code));
    }
    push_new(cell);
  }
  /// Appends n cells to the current ray (begin_ray first): cells[i], entered through face dirs[i] of
  /// traverse_ray_3d_indexed (dirs[0] is not read). The same result as n calls of push, with the codes
  /// written in one pass: a camera view's traversal fills cells and dirs as 4-byte values, which the
  /// compiler cannot take for its own state, where one-byte stores could be (C++ lets a char alias
  /// anything) and kept the traversal's state in memory.
  void push_ray(const std::uint32_t* cells, const std::uint32_t* dirs, std::size_t n);
  /// push(cell) for a cell entered through face `direction` of traverse_ray_3d_indexed (−1: none): a
  /// view's steps are one per direction, so the code is looked up once per direction, not per cell.
  void push(std::uint32_t cell, int direction) {
    if (direction >= 0 && out_.coded_ && !ray_empty_) {
      const int code = direction_code_[static_cast<std::size_t>(direction)];
      if (code >= 0) return append(cell, static_cast<std::uint8_t>(code));
      push(cell);
      if (out_.coded_) direction_code_[static_cast<std::size_t>(direction)] = out_.codes_.back();
      return;
    }
    push(cell);
  }
  /// Cells so far: the position of the next one pushed.
  std::uint32_t size() const {
    return static_cast<std::uint32_t>(out_.coded_ ? out_.codes_.size() : out_.plain_.size());
  }
  RayCells finish();

 private:
  void switch_to_plain();
  /// push for a ray's first cell, a step not taken before, or the plain form.
  void push_new(std::uint32_t cell);
  /// Appends a coded cell after a ray's first (the lead cell is the last one within kLead of it).
  void append(std::uint32_t cell, std::uint8_t code) {
    if (out_.codes_.size() - out_.ray_begin_.back() <= kLead) out_.lead_.back() = cell;
    out_.codes_.push_back(code);
    last_ = cell;
  }

  RayCells out_;
  bool ray_empty_ = true;
  std::uint32_t last_ = 0;                                     ///< the current ray's last cell
  std::array<int, 6> direction_code_{-1, -1, -1, -1, -1, -1};  ///< push(cell, direction): code per face, −1 unknown
};

}  // namespace explore
