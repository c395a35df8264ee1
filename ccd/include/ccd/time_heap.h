// A heap of entries by their `time`, the earliest on top: RSS-CA-ToC's waiting pairs
// (rssca_toc.h). Written out rather than std::push_heap and std::pop_heap, so an entry is
// copied once into its slot (through std::push_heap's temporary a query took 2-3% longer),
// and with sixteen children a slot, 16i + 1 to 16i + 16: a quarter of a binary heap's levels
// for a hole to sink through, each slot's children side by side in memory and compared
// without branches (2.3% to 3.5% less time a query than four children a slot;
// ccd/MEASUREMENTS.md, "The heap's width").
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ccd {

inline constexpr std::size_t kTimeHeapChildren = 16;

// Puts `entry` at `hole` of `heap` or above it, moving the later entries on its way down.
template <class Entry>
void time_heap_sift_up(std::vector<Entry>& heap, std::size_t hole, const Entry& entry) {
  while (hole > 0) {
    const std::size_t parent = (hole - 1) / kTimeHeapChildren;
    if (!(heap[parent].time > entry.time)) break;
    heap[hole] = heap[parent];
    hole = parent;
  }
  heap[hole] = entry;
}

// Adds `entry` to `heap` (the caller sees to its capacity).
template <class Entry>
void time_heap_push(std::vector<Entry>& heap, const Entry& entry) {
  heap.emplace_back();
  time_heap_sift_up(heap, heap.size() - 1, entry);
}

// Takes the earliest entry off a non-empty `heap`.
template <class Entry>
Entry time_heap_pop(std::vector<Entry>& heap) {
  const Entry top = heap.front();
  const Entry last = heap.back();
  heap.pop_back();
  const std::size_t size = heap.size();
  if (size == 0) return top;
  // The hole left at the root sinks along the earliest children to a leaf, where `last`
  // goes in and rises to its place.
  std::size_t hole = 0;
  for (std::size_t first = 1; first < size; first = kTimeHeapChildren * hole + 1) {
    std::size_t earliest = first;
    double earliest_time = heap[first].time;
    const std::size_t end = std::min(first + kTimeHeapChildren, size);
    for (std::size_t c = first + 1; c < end; ++c) {  // without branches: which child is earliest is a coin toss
      const double t = heap[c].time;
      const bool earlier = t < earliest_time;
      earliest = earlier ? c : earliest;
      earliest_time = earlier ? t : earliest_time;
    }
    heap[hole] = heap[earliest];
    hole = earliest;
  }
  time_heap_sift_up(heap, hole, last);
  return top;
}

}  // namespace ccd
