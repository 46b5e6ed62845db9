#include "aobest/planners/search_tree.hpp"

#include <doctest/doctest.h>

using namespace aobest;

TEST_CASE("pruning keeps cheap nodes with kept parents and compacts indices") {
    SearchTree<int, int> tree;
    tree.reset(0);
    const auto a = tree.add(1, 0, 0, 1.0, 0.1);   // kept
    const auto b = tree.add(2, 0, 0, 5.0, 0.1);   // pruned (cost)
    tree.add(3, 0, a, 2.0, 0.2);                  // kept
    tree.add(4, 0, b, 5.5, 0.2);                  // pruned (parent and cost)
    tree.add(5, 0, a, 3.9, 0.3);                  // kept
    tree.prune_above(4.0);
    REQUIRE(tree.size() == 4);
    CHECK(tree[0].belief == 0);
    CHECK(tree[1].belief == 1);
    CHECK(tree[2].belief == 3);
    CHECK(tree[2].parent == 1);
    CHECK(tree[3].belief == 5);
    CHECK(tree[3].parent == 1);
    CHECK(tree.path_to(3) == std::vector<std::size_t>{0, 1, 3});
}
