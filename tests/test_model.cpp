// The adjacency-list model on its own: the contract's semantics in its own code, and
// rejections that leave it unchanged.
#include <gtest/gtest.h>

#include "topofuzz/oracles/adjacency_model.hpp"
#include "topofuzz/oracles/validity.hpp"

namespace topofuzz::model {
namespace {

Gap at(int v) { return Gap{true, v, {}}; }
Gap after(int e, bool plus) { return Gap{false, -1, End{e, plus}}; }

TEST(AdjacencyModel, SameGapAndPlacement) {
  AdjacencyModel m;
  m.create_vertex();
  m.create_vertex();
  EXPECT_EQ(m.insert_edge(at(0), at(1)), 0);
  EXPECT_EQ(m.insert_edge(after(0, true), after(0, true)), 1);
  EXPECT_EQ(m.rotation(0), (std::vector<End>{{0, true}, {1, true}, {1, false}}));
  EXPECT_EQ(m.next(End{1, false}), (End{0, true}));
  EXPECT_EQ(m.face_count(), 2);
  EXPECT_EQ(m.component_count(), 1);
  EXPECT_FALSE(validate_adjacency(m.lists()));
}

TEST(AdjacencyModel, SelfLoopOnPointSphere) {
  AdjacencyModel m;
  m.create_vertex();
  m.insert_edge(at(0), at(0));
  EXPECT_EQ(m.rotation(0), (std::vector<End>{{0, true}, {0, false}}));
  std::vector<int> spheres;
  EXPECT_EQ(m.faces(&spheres).size(), 2u);
  EXPECT_TRUE(spheres.empty());
  m.delete_edge(0);
  EXPECT_EQ(m.faces(&spheres).size(), 1u);
  EXPECT_EQ(spheres, (std::vector<int>{0}));
}

TEST(AdjacencyModel, RejectionsChangeNothing) {
  AdjacencyModel m;
  m.create_vertex();
  m.create_vertex();
  m.insert_edge(at(0), at(1));
  m.create_vertex();
  m.delete_vertex(2);
  const AdjacencyLists before = m.lists();
  auto same = [&] {
    const auto& now = m.lists();
    return now.lists == before.lists && now.ends == before.ends;
  };
  EXPECT_THROW(m.delete_vertex(0), ModelError);      // has edges
  EXPECT_THROW(m.delete_vertex(2), ModelError);      // deleted
  EXPECT_THROW(m.delete_vertex(7), ModelError);      // never created
  EXPECT_THROW(m.delete_edge(3), ModelError);        // never created
  EXPECT_THROW(m.insert_edge(at(0), at(1)), ModelError);           // not isolated
  EXPECT_THROW(m.insert_edge(after(0, true), at(2)), ModelError);  // second corner deleted
  EXPECT_THROW(m.insert_edge(after(4, true), after(0, false)), ModelError);
  EXPECT_TRUE(same());
  m.delete_edge(0);
  EXPECT_THROW(m.delete_edge(0), ModelError);  // deleted
  EXPECT_EQ(m.edge_count(), 0);
  EXPECT_EQ(m.vertex_count(), 2);
}

}  // namespace
}  // namespace topofuzz::model
