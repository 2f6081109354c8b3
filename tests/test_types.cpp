// The value types every stage shares (types.h): the flat index lists and their views.
#include "featurelines/types.h"

#include <catch2/catch.hpp>

#include <set>
#include <vector>

using namespace featurelines;

namespace {

std::vector<Index> as_vector(IndexRange r) { return std::vector<Index>(r.begin(), r.end()); }

}  // namespace

TEST_CASE("index lists: lists appended in order are read back, empty ones included") {
  IndexLists lists;
  CHECK(lists.size() == 0);
  const std::vector<Index> first = {7, 3, 9};
  const std::vector<Index> none;
  const std::set<Index> third = {5, 1};  // any iterator: the set's order, 1 then 5
  lists.append(first.begin(), first.end());
  lists.append(none.begin(), none.end());
  lists.append(third.begin(), third.end());
  REQUIRE(lists.size() == 3);
  // Two flat arrays, list i at items[offsets[i] .. offsets[i+1]).
  CHECK(lists.offsets == std::vector<Index>{0, 3, 3, 5});
  CHECK(lists.items == std::vector<Index>{7, 3, 9, 1, 5});
  CHECK(as_vector(lists[0]) == first);
  CHECK(lists[1].empty());
  CHECK(lists[1].size() == 0);
  CHECK(as_vector(lists[2]) == std::vector<Index>{1, 5});
  CHECK(lists[0].size() == 3);
  CHECK(lists[0][1] == 3);
  CHECK(lists[2][0] == 1);
}

TEST_CASE("index lists: a view is into the flat array, not a copy") {
  IndexLists lists;
  const std::vector<Index> a = {4, 2};
  lists.append(a.begin(), a.end());
  const IndexRange view = lists[0];
  CHECK(view.begin() == lists.items.data());
  CHECK(view.end() == lists.items.data() + 2);
  lists.items[1] = 8;
  CHECK(view[1] == 8);
  CHECK(IndexRange{}.empty());
  CHECK(IndexRange{}.size() == 0);
}
