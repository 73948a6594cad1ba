// Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
// This file is part of the LCT_mesh_optimization package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s)     : LCT_mesh_optimization contributors
#ifndef CGAL_LCT_INTERNAL_FLAT_STAMP_MAP_H
#define CGAL_LCT_INTERNAL_FLAT_STAMP_MAP_H

// A map from keys to 64-bit stamps in one flat array (open addressing, linear probing), for the
// flip passes' memory of the edges and faces that failed: millions of insertions, lookups and
// erasures per run, where a node-based std::unordered_map allocates and frees one node each.
// clear() is O(1) (an epoch counter); an erased key keeps its slot as a tombstone until the
// table is rebuilt. The stamps are kept as 32-bit offsets from a base that the owner moves on
// (clear, release) before they run out.

#include <CGAL/assertions.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCT {
namespace internal {

/// the finaliser of splitmix64: a mixing hash for integer keys (std::hash is the identity)
struct Mixed_uint64_hash
{
  std::size_t operator()(std::uint64_t x) const
  {
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBull;
    x ^= x >> 31;
    return std::size_t(x);
  }
};

template <typename Key, typename Hash>
class Flat_stamp_map
{
public:
  /// the stamps are stored as 32-bit offsets from a base (a slot takes 16 bytes for a 64-bit
  /// key, 20 for a face); the stamps set must lie in [base(), base() + max_offset())
  static constexpr std::uint64_t max_offset() { return std::uint64_t(1) << 32; }
  std::uint64_t base() const { return m_base; }

  /// is k in the map? its stamp in `stamp`
  bool find(const Key& k, std::uint64_t& stamp) const
  {
    if(m_slots.empty()) return false;
    for(std::size_t i = Hash()(k) & m_mask;; i = (i + 1) & m_mask) {
      const Slot& s = m_slots[i];
      if(s.epoch != m_epoch) return false;
      if(s.key == k) {
        if(!s.live) return false;
        stamp = m_base + s.offset;
        return true;
      }
    }
  }
  void set(const Key& k, std::uint64_t stamp)
  {
    CGAL_precondition(stamp >= m_base && stamp - m_base < max_offset());
    if(4 * (m_used + 1) > 3 * m_slots.size()) rebuild(); // load at most 0.75
    std::size_t i = Hash()(k) & m_mask;
    for(;; i = (i + 1) & m_mask) {
      Slot& s = m_slots[i];
      if(s.epoch != m_epoch) { s.epoch = m_epoch; s.key = k; ++m_used; break; }
      if(s.key == k) break;
    }
    m_slots[i].offset = std::uint32_t(stamp - m_base);
    m_slots[i].live = true;
  }
  void erase(const Key& k)
  {
    if(m_slots.empty()) return;
    for(std::size_t i = Hash()(k) & m_mask;; i = (i + 1) & m_mask) {
      Slot& s = m_slots[i];
      if(s.epoch != m_epoch) return;
      if(s.key == k) { s.live = false; return; }
    }
  }
  /// keeps only the keys k with keep(k) (and drops the tombstones)
  template <typename Keep>
  void retain(Keep keep)
  {
    for(Slot& s : m_slots)
      if(s.epoch == m_epoch && s.live && !keep(s.key)) s.live = false;
    rebuild();
  }
  /// the slots in use (live keys and tombstones)
  std::size_t used() const { return m_used; }
  /// empties the map; the stamps set next are at least new_base
  void clear(std::uint64_t new_base)
  {
    clear();
    m_base = new_base;
  }
  /// the same, and frees the memory
  void release(std::uint64_t new_base)
  {
    std::vector<Slot>().swap(m_slots);
    m_mask = m_used = 0;
    m_epoch = 1;
    m_base = new_base;
  }

private:
  struct Slot
  {
    Key key;
    std::uint32_t offset;
    std::uint16_t epoch = 0;
    bool live = false;
  };

  void clear()
  {
    if(++m_epoch == 0) { // the epoch wrapped: really empty the slots
      for(Slot& s : m_slots) s.epoch = 0;
      m_epoch = 1;
    }
    m_used = 0;
  }

  /// tombstones are dropped; the capacity is the smallest power of two (at least 1024) that the
  /// live keys fill to at most a half. The live entries are copied out first, so that the old
  /// and the new table are never allocated together
  void rebuild()
  {
    std::size_t count = 0;
    for(const Slot& s : m_slots) count += (s.epoch == m_epoch && s.live);
    std::vector<std::pair<Key, std::uint32_t>> live;
    live.reserve(count);
    for(const Slot& s : m_slots)
      if(s.epoch == m_epoch && s.live) live.push_back({s.key, s.offset});
    std::size_t n = 1024;
    while(2 * (live.size() + 1) > n) n *= 2;
    if(n == m_slots.size()) {
      clear();
    } else {
      std::vector<Slot>().swap(m_slots);
      m_slots.assign(n, Slot());
      m_epoch = 1;
      m_used = 0;
    }
    m_mask = n - 1;
    for(const auto& e : live) set(e.first, m_base + e.second);
  }

  std::vector<Slot> m_slots;
  std::size_t m_mask = 0, m_used = 0;
  std::uint16_t m_epoch = 1;
  std::uint64_t m_base = 0;
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_FLAT_STAMP_MAP_H
