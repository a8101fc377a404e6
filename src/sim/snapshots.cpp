#include "snapshots.hpp"

#include <algorithm>

#include "agreed.hpp"

namespace polydem::sim::detail {

Snapshots::Snapshots(const World &w, Real every, const std::filesystem::path &dir, const io::Checkpoint *resumed)
    : every_(every) {
  if (!(every_ > 0)) return;
  if (resumed) {
    next_ = resumed->scalar("snapshot.next");
    count_ = static_cast<int>(resumed->scalar("snapshot.count"));
  }
  for (int t = 0; t < w.num_shapes(); ++t) {
    const geometry::ShapeTemplate &s = w.shape(t);
    io::SnapshotShape out{s.core.vertices, {}, s.radius};
    for (int f = 0; f < s.core.num_faces(); ++f)
      out.faces.emplace_back(s.core.face_vertices.begin() + s.core.face_offsets[f],
                             s.core.face_vertices.begin() + s.core.face_offsets[f + 1]);
    shapes_.push_back(std::move(out));
  }
  agreed(w.comm(), [&] { writer_.emplace(dir.string(), count_); });
}

void Snapshots::save(Scalars &s) const {
  if (!(every_ > 0)) return;
  s.emplace_back("snapshot.next", next_);
  s.emplace_back("snapshot.count", count_);
}

void Snapshots::maybe(const World &w) {
  if (!(every_ > 0)) return;
  const Real eps = 1e-9 * w.options().dt;
  if (w.time() + eps < next_) return;
  while (next_ <= w.time() + eps) next_ += every_;
  const std::vector<particles::Particle> all = w.gather();                 // collective
  const std::vector<std::pair<Gid, int>> touching = w.contacts_per_body(); // collective
  std::vector<io::SnapshotWall> walls;
  for (const WallInit &x : w.walls()) walls.push_back({x.name, x.plane.point, x.plane.normal});
  agreed(w.comm(), [&] {
    std::vector<io::SnapshotBody> bodies;
    bodies.reserve(all.size());
    for (const particles::Particle &p : all) {
      const auto it = std::lower_bound(touching.begin(), touching.end(), p.gid,
                                       [](const std::pair<Gid, int> &e, Gid g) { return e.first < g; });
      const int n = it != touching.end() && it->first == p.gid ? it->second : 0;
      bodies.push_back({p.gid, p.shape, p.scale, p.x, p.q, p.v, p.omega, n});
    }
    writer_->write(w.time(), w.steps(), shapes_, bodies, walls, w.options().box);
  });
  ++count_;
}

} // namespace polydem::sim::detail
