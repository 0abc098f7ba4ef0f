#pragma once
// A grid map: width x height cells, each passable or blocked. Cell (x, y) is column x,
// row y, 0-based, as in MovingAI files. In coordinates, the centre of cell (x, y) is the
// point (x, y) and the cell covers the closed square [x-0.5, x+0.5] x [y-0.5, y+0.5].
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace mapf {

/// A grid map of passable and blocked cells (a MovingAI .map).
class GridMap {
 public:
  GridMap() = default;
  /// A width x height map with every cell passable. Throws std::invalid_argument unless
  /// 0 <= width, height and width * height fits a vertex id.
  GridMap(int width, int height) : width_(width), height_(height), blocked_(cellCount(width, height), 0) {}

  int width() const { return width_; }    ///< columns
  int height() const { return height_; }  ///< rows
  /// Whether (x, y) is a cell of the map.
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// Whether (x, y) is blocked; cells outside the map are blocked.
  bool blocked(int x, int y) const { return !inside(x, y) || blocked_[index(x, y)]; }
  /// Whether (x, y) is inside the map and not blocked.
  bool passable(int x, int y) const { return !blocked(x, y); }
  /// Blocks or frees the cell (x, y), which must be inside the map.
  void setBlocked(int x, int y, bool b) { blocked_[index(x, y)] = b ? 1 : 0; }
  /// The number of passable cells.
  int numPassable() const;

  /// Name the map was read from (for messages and benchmark tables); may be empty.
  const std::string& name() const { return name_; }
  void setName(std::string n) { name_ = std::move(n); }  ///< sets name()

 private:
  static std::size_t cellCount(int width, int height) {
    if (width < 0 || height < 0 ||
        static_cast<long long>(width) * height > std::numeric_limits<int>::max())
      throw std::invalid_argument("a grid of " + std::to_string(width) + " x " + std::to_string(height) +
                                  " cells is too large");
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

  int width_ = 0, height_ = 0;
  std::vector<char> blocked_;
  std::string name_;
};

}  // namespace mapf
