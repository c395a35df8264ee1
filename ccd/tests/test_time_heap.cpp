// The time heap (time_heap.h) against a sorted list: every entry taken off in time order,
// through heaps of one level to several, pushes and pops interleaved as the search does.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "ccd/time_heap.h"

namespace {

struct Entry {
  double time;
  int id;
};

// Pushes `count` entries of random times (a few repeated), then alternates a pop with a push
// of a later time, as a pair taken and put to wait again; then empties the heap. Each pop
// must give the earliest time left, and each entry must come out once.
void check_against_sorted(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Entry> heap;
  std::multiset<double> left;
  std::vector<int> seen(static_cast<std::size_t>(3 * count), 0);
  int next_id = 0;
  auto push = [&](double t) {
    ccd::time_heap_push(heap, Entry{t, next_id++});
    left.insert(t);
  };
  auto pop = [&]() {
    const Entry e = ccd::time_heap_pop(heap);
    EXPECT_EQ(e.time, *left.begin()) << "not the earliest time left";
    left.erase(left.begin());
    ++seen[static_cast<std::size_t>(e.id)];
    return e;
  };
  for (int i = 0; i < count; ++i) push(i % 7 == 0 ? 0.5 : unit(rng));
  for (int i = 0; i < count; ++i) push(pop().time + unit(rng));
  while (!heap.empty()) pop();
  EXPECT_TRUE(left.empty());
  for (int id = 0; id < next_id; ++id) EXPECT_EQ(seen[static_cast<std::size_t>(id)], 1) << "entry " << id;
}

TEST(TimeHeap, TakesEntriesInTimeOrderAtEverySize) {
  // Sizes within one slot's children, just past it, and over three levels.
  for (const int count : {1, 2, 16, 17, 18, 300, 5000}) check_against_sorted(count, static_cast<unsigned>(count));
}

}  // namespace
