// The qhull driver: one RAII session per hull (reentrant libqhull_r, qhT on the stack), errors
// captured in a memory stream and rethrown as polydem::Error. qhull's own setjmp/longjmp stays
// inside qh_new_qhull, so no C++ frame is jumped over.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" {
#include <libqhull_r/libqhull_r.h>
#include <libqhull_r/poly_r.h>
}

#include "hull_internal.hpp"
#include "polydem/core/error.hpp"

namespace polydem::geometry::detail {

namespace {

class QhullSession {
public:
  QhullSession() {
    err_ = open_memstream(&buf_, &len_);
    qh_zero(&qh_, err_);
  }
  ~QhullSession() {
    if (ran_) {
      qh_freeqhull(&qh_, !qh_ALL);
      int curlong = 0, totlong = 0;
      qh_memfreeshort(&qh_, &curlong, &totlong);
    }
    if (err_) std::fclose(err_);
    std::free(buf_);
  }
  QhullSession(const QhullSession &) = delete;
  QhullSession &operator=(const QhullSession &) = delete;

  qhT *get() { return &qh_; }

  /// Runs qhull on n points of dimension dim; throws with qhull's message on failure.
  void run(int dim, std::vector<coordT> &coords) {
    char options[] = "qhull";
    const int n = static_cast<int>(coords.size()) / dim;
    ran_ = true;
    const int code = qh_new_qhull(&qh_, dim, n, coords.data(), False, options, nullptr, err_);
    if (code != 0) throw Error("convex_hull: qhull failed (exit code " + std::to_string(code) + "): " + message());
  }

private:
  // qhull's first paragraph (code and reason); the rest is its long diagnostic report.
  std::string message() {
    if (!err_) return "(no message)";
    std::fflush(err_);
    std::string text = buf_ ? std::string(buf_, len_) : std::string();
    text = text.substr(0, text.find("\n\n"));
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text.empty() ? std::string("(no message)") : text;
  }

  qhT qh_;
  FILE *err_ = nullptr;
  char *buf_ = nullptr;
  std::size_t len_ = 0;
  bool ran_ = false;
};

} // namespace

std::vector<int> qhull_2d_vertices(const std::vector<double> &xy) {
  std::vector<coordT> coords(xy.begin(), xy.end());
  QhullSession session;
  session.run(2, coords);
  qhT *qh = session.get();
  std::vector<int> ids;
  vertexT *vertex;
  FORALLvertices ids.push_back(qh_pointid(qh, vertex->point));
  return ids;
}

std::vector<HullFace> qhull_3d_facets(const std::vector<Vec3> &points) {
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const Vec3 &p : points) coords.insert(coords.end(), {p.x, p.y, p.z});
  QhullSession session;
  session.run(3, coords);
  qhT *qh = session.get();
  std::vector<HullFace> faces;
  facetT *facet;
  vertexT *vertex, **vertexp;
  FORALLfacets {
    HullFace face;
    setT *ordered = qh_facet3vertex(qh, facet);
    FOREACHvertex_(ordered) face.ids.push_back(qh_pointid(qh, vertex->point));
    qh_settempfree(qh, &ordered);
    face.normal = {facet->normal[0], facet->normal[1], facet->normal[2]};
    // qh_facet3vertex's cyclic order depends on the facet's orientation flag: fix it up so the
    // polygon is counter-clockwise about the outward normal.
    if (dot(newell_normal(face.ids, points), face.normal) < 0) std::reverse(face.ids.begin(), face.ids.end());
    faces.push_back(std::move(face));
  }
  return faces;
}

} // namespace polydem::geometry::detail
