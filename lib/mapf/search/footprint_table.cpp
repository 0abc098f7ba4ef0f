#include <mapf/search/footprint_table.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mapf {

namespace {

double length(Cell d) { return std::hypot(d.x, d.y); }

Point at(Cell c) { return Point{double(c.x), double(c.y), 0}; }

}  // namespace

FootprintTable::FootprintTable(const Problem& problem, std::unique_ptr<FootprintGeometry> geometry,
                               const Deadline& deadline)
    : grid_(*problem.grid), geometry_(std::move(geometry)) {
  if (!problem.onGrid()) throw std::invalid_argument("FootprintTable needs a grid problem");
  dirs_.push_back({0, 0});
  for (const Cell& d : moveSet(grid_.neighborhood())) dirs_.push_back(d);
  for (auto& row : dirIndex_)
    for (int& x : row) x = -1;
  for (int i = 0; i < static_cast<int>(dirs_.size()); ++i)
    dirIndex_[dirs_[i].x + 3][dirs_[i].y + 3] = i;

  const size_t n = numFootprints(), d = dirs_.size();
  blocks_.resize(n * n * d * d);
  offsets_.resize(n * n * d);

  const Graph& g = grid_.graph();
  const GridMap& map = grid_.map();
  // A clear() query of a large footprint sweeps many cells: the deadline is checked every 64
  // vertices (and the table left incomplete when it expired).
  auto late = [&](VertexId v) { return (v & 63) == 0 && deadline.expired(); };
  for (int f = 0; f < numFootprints(); ++f) {
    std::vector<char> ok(g.numVertices(), 0);
    for (VertexId v = 0; v < g.numVertices(); ++v) {
      if (late(v)) return;
      const Cell c = grid_.cellOf(v);
      ok[v] = geometry_->clear(f, map, c, c);
    }
    Graph sub(g.dimension());
    for (VertexId v = 0; v < g.numVertices(); ++v) sub.addVertex(g.position(v));
    for (VertexId u = 0; u < g.numVertices(); ++u) {
      if (late(u)) return;
      if (!ok[u]) continue;
      for (const Edge& e : g.neighbors(u))
        if (ok[e.to] && geometry_->clear(f, map, grid_.cellOf(u), grid_.cellOf(e.to)))
          sub.addEdge(u, e.to, e.weight);
    }
    usable_.push_back(std::make_unique<StepGraph>(sub));
    usableVertex_.push_back(std::move(ok));
  }
}

int FootprintTable::direction(VertexId u, VertexId v) const {
  const Cell a = grid_.cellOf(u), b = grid_.cellOf(v);
  const int dx = b.x - a.x, dy = b.y - a.y;
  if (dx < -3 || dx > 3 || dy < -3 || dy > 3) return -1;
  return dirIndex_[dx + 3][dy + 3];
}

FootprintTable::Block& FootprintTable::block(int fa, int fb, int da, int db) const {
  const size_t n = numFootprints(), d = dirs_.size();
  std::unique_ptr<Block>& slot = blocks_[((fa * n + fb) * d + da) * d + db];
  if (!slot) {
    slot = std::make_unique<Block>();
    // Colliding needs the reference points closer than both bounding radii at some moment;
    // they start `offset` apart and each moves at most its move's length. Two cells of the
    // grid are never farther apart than its larger side, whatever the radii (which may be
    // too large for an int).
    const double reach = geometry_->boundingRadius(fa) + geometry_->boundingRadius(fb) +
                         length(dirs_[da]) + length(dirs_[db]);
    const double widest = std::max(grid_.map().width(), grid_.map().height());
    slot->reach = static_cast<int>(std::min(std::floor(reach) + 1, widest));
    const size_t side = 2 * static_cast<size_t>(slot->reach) + 1;
    slot->hit.assign(side * side, -1);
  }
  return *slot;
}

bool FootprintTable::lookup(Block& blk, int fa, int fb, int da, int db, int dx, int dy) const {
  if (dx < -blk.reach || dx > blk.reach || dy < -blk.reach || dy > blk.reach) return false;
  const size_t side = 2 * static_cast<size_t>(blk.reach) + 1;
  signed char& h = blk.hit[static_cast<size_t>(dy + blk.reach) * side + (dx + blk.reach)];
  if (h < 0) {
    const Cell a0{0, 0}, b0{dx, dy};
    const StepMotion a{at(a0), at({dirs_[da].x, dirs_[da].y})};
    const StepMotion b{at(b0), at({dx + dirs_[db].x, dy + dirs_[db].y})};
    h = geometry_->collide(fa, a, fb, b) ? 1 : 0;
  }
  return h == 1;
}

bool FootprintTable::collide(int fa, GridAction a, int fb, GridAction b) const {
  const int da = direction(a.from, a.to), db = direction(b.from, b.to);
  if (da < 0 || db < 0) throw std::invalid_argument("FootprintTable: not an action of the grid");
  const Cell ca = grid_.cellOf(a.from), cb = grid_.cellOf(b.from);
  return lookup(block(fa, fb, da, db), fa, fb, da, db, cb.x - ca.x, cb.y - ca.y);
}

const std::vector<FootprintTable::Offset>& FootprintTable::collidingOffsets(int fa, int fb,
                                                                            int db) const {
  const size_t n = numFootprints(), d = dirs_.size();
  std::unique_ptr<std::vector<Offset>>& slot = offsets_[(fa * n + fb) * d + db];
  if (!slot) {
    slot = std::make_unique<std::vector<Offset>>();
    for (int da = 0; da < static_cast<int>(d); ++da) {
      Block& blk = block(fa, fb, da, db);
      for (int dy = -blk.reach; dy <= blk.reach; ++dy)
        for (int dx = -blk.reach; dx <= blk.reach; ++dx)
          if (lookup(blk, fa, fb, da, db, dx, dy)) slot->push_back({dx, dy, da});
    }
  }
  return *slot;
}

void FootprintTable::collidingActions(int fa, int fb, GridAction b,
                                      std::vector<GridAction>& out) const {
  const int db = direction(b.from, b.to);
  if (db < 0) throw std::invalid_argument("FootprintTable: not an action of the grid");
  const Cell cb = grid_.cellOf(b.from);
  for (const Offset& o : collidingOffsets(fa, fb, db)) {
    const Cell from{cb.x - o.dx, cb.y - o.dy};
    const VertexId u = grid_.vertexAt(from.x, from.y);
    if (u == kNoVertex || !usableVertex_[fa][u]) continue;
    const VertexId v = grid_.vertexAt(from.x + dirs_[o.dir].x, from.y + dirs_[o.dir].y);
    if (v == kNoVertex || !usableVertex_[fa][v]) continue;
    out.push_back({u, v});
  }
}

}  // namespace mapf
