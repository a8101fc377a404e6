#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "polydem/core/error.hpp"
#include "polydem/domain/cell_grid.hpp"

namespace polydem::domain {
namespace {

Box box_of(Vec3 lo, Vec3 hi, std::array<bool, 3> periodic = {false, false, false}) { return {lo, hi, periodic}; }

TEST(CellGridTest, CountsAreTheMostCellsNoNarrowerThanMinWidth) {
  const Box box = box_of({-1, 0, 2}, {1, 0.35, 2.999}, {true, false, true});
  const CellGrid g = CellGrid::of(box, 0.1);
  EXPECT_EQ(g.n, (std::array<int, 3>{20, 3, 9}));
  EXPECT_EQ(g.count(), 20 * 3 * 9);
  EXPECT_EQ(g.periodic, box.periodic);
  EXPECT_EQ(g.lo, box.lo);
  for (int a = 0; a < 3; ++a) {
    EXPECT_GE(g.cell[a], 0.1);
    EXPECT_NEAR(g.cell[a] * g.n[a], box.length()[a], 1e-12);
    EXPECT_LT(box.length()[a] / (g.n[a] + 1), 0.1); // one more cell would be too narrow
  }
}

TEST(CellGridTest, AtLeastOneCellWhenTheBoxIsNarrowerThanMinWidth) {
  const CellGrid g = CellGrid::of(box_of({0, 0, 0}, {0.5, 2, 0.99}), 1.0);
  EXPECT_EQ(g.n, (std::array<int, 3>{1, 2, 1}));
  EXPECT_DOUBLE_EQ(g.cell.x, 0.5);
  EXPECT_DOUBLE_EQ(g.cell.y, 1.0);
}

TEST(CellGridTest, WidthsNeverRoundBelowMinWidth) {
  for (int i = 1; i < 300; ++i) {
    const Real w = 0.01 * i + 1e-3 / i;
    const CellGrid g = CellGrid::of(box_of({0, 0, 0}, {1.7, 3.1, 0.3 * i}), w);
    for (int a = 0; a < 3; ++a) EXPECT_TRUE(g.n[a] == 1 || g.cell[a] >= w) << "w=" << w << " axis " << a;
  }
}

TEST(CellGridTest, IndexAndCoordsAreInverse) {
  const CellGrid g = CellGrid::of(box_of({0, 0, 0}, {5, 3, 4}), 1.0);
  ASSERT_EQ(g.count(), 60);
  for (int i = 0; i < g.count(); ++i) EXPECT_EQ(g.index(g.coords(i)), i);
  for (int z = 0; z < g.n[2]; ++z)
    for (int y = 0; y < g.n[1]; ++y)
      for (int x = 0; x < g.n[0]; ++x) EXPECT_EQ(g.coords(g.index({x, y, z})), (std::array<int, 3>{x, y, z}));
  EXPECT_EQ(g.index({1, 0, 0}), 1);
  EXPECT_EQ(g.index({0, 1, 0}), 5);
  EXPECT_EQ(g.index({0, 0, 1}), 15);
}

TEST(CellGridTest, CellOfBoundariesAndClamping) {
  const CellGrid g = CellGrid::of(box_of({-2, 0, 1}, {2, 1, 2}, {true, false, false}), 1.0);
  ASSERT_EQ(g.n, (std::array<int, 3>{4, 1, 1}));
  EXPECT_EQ(g.cell_of({-2, 0, 1}), 0);     // lo belongs to the first cell
  EXPECT_EQ(g.cell_of({-1, 0.5, 1.5}), 1); // a cell face belongs to the upper cell
  EXPECT_EQ(g.cell_of({-1e-12, 0.5, 1.5}), 1);
  EXPECT_EQ(g.cell_of({0, 0.5, 1.5}), 2);
  EXPECT_EQ(g.cell_of({2, 0.5, 1.5}), 3); // hi (rounding) stays in the last cell
  EXPECT_EQ(g.cell_of({std::nextafter(2.0, 0.0), 0.5, 1.5}), 3);
  EXPECT_EQ(g.cell_of({-7, -3, 0}), 0); // outside: nearest cell, periodic axes too
  EXPECT_EQ(g.cell_of({9, 4, 5}), 3);
  EXPECT_EQ(g.cell_of({1e300, -1e300, 1e300}), 3); // far outside: no int overflow
}

TEST(CellGridTest, CellOfNonFinitePositionThrows) {
  const CellGrid g = CellGrid::of(box_of({0, 0, 0}, {1, 1, 1}), 0.5);
  EXPECT_THROW(g.cell_of({0.5, std::numeric_limits<Real>::quiet_NaN(), 0.5}), Error);
}

TEST(CellGridTest, BadInputThrowsNamingTheValue) {
  const Box box = box_of({0, 0, 0}, {1, 1, 1});
  for (const Real w : {0.0, -1.0, std::numeric_limits<Real>::infinity(), std::numeric_limits<Real>::quiet_NaN()})
    EXPECT_THROW(CellGrid::of(box, w), Error) << w;
  try {
    CellGrid::of(box_of({0, 0, 0}, {1, 0, 1}), 0.1);
    FAIL() << "expected an Error";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("box length along y"), std::string::npos) << e.what();
  }
  try {
    CellGrid::of(box, 1e-3); // 1000^3 cells
    FAIL() << "expected an Error";
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("1000 x 1000 x 1000"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CellGrid::of(box, 1e-300), Error); // per-axis count beyond int
}

} // namespace
} // namespace polydem::domain
