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
// table is rebuilt.

#include <cstdint>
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
  /// the stamp of k, or nullptr
  const std::uint64_t* find(const Key& k) const
  {
    if(m_slots.empty()) return nullptr;
    for(std::size_t i = Hash()(k) & m_mask;; i = (i + 1) & m_mask) {
      const Slot& s = m_slots[i];
      if(s.epoch != m_epoch) return nullptr;
      if(s.key == k) return s.live ? &s.value : nullptr;
    }
  }
  void set(const Key& k, std::uint64_t value)
  {
    if(10 * (m_used + 1) > 7 * m_slots.size()) rebuild(); // load at most 0.7
    std::size_t i = Hash()(k) & m_mask;
    for(;; i = (i + 1) & m_mask) {
      Slot& s = m_slots[i];
      if(s.epoch != m_epoch) { s.epoch = m_epoch; s.key = k; ++m_used; break; }
      if(s.key == k) break;
    }
    m_slots[i].value = value;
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
  void clear()
  {
    if(++m_epoch == 0) { // the epoch wrapped: really empty the slots
      for(Slot& s : m_slots) s.epoch = 0;
      m_epoch = 1;
    }
    m_used = 0;
  }

private:
  struct Slot
  {
    Key key;
    std::uint64_t value;
    std::uint16_t epoch = 0;
    bool live = false;
  };

  /// tombstones are dropped; the capacity doubles until the live keys fill at most 35% of it
  void rebuild()
  {
    std::vector<Slot> old;
    old.swap(m_slots);
    std::size_t live = 0;
    for(const Slot& s : old) live += (s.epoch == m_epoch && s.live);
    std::size_t n = old.empty() ? 1024 : old.size();
    while(20 * (live + 1) > 7 * n) n *= 2;
    m_slots.assign(n, Slot());
    m_mask = n - 1;
    const std::uint16_t e = m_epoch;
    m_epoch = 1;
    m_used = 0;
    for(const Slot& s : old)
      if(s.epoch == e && s.live) set(s.key, s.value);
  }

  std::vector<Slot> m_slots;
  std::size_t m_mask = 0, m_used = 0;
  std::uint16_t m_epoch = 1;
};

} // namespace internal
} // namespace LCT
} // namespace CGAL

#endif // CGAL_LCT_INTERNAL_FLAT_STAMP_MAP_H
