//===- PtrMap.h - Hash maps and sets keyed by pointers ----------*- C++ -*-===//
//
// Open addressing with linear probing in one flat array, after LLVM's
// DenseMap: no allocation per entry, which matters because passes and the
// emitter keep several maps with one entry per op, and std::unordered_map
// spent more time in malloc than the passes did in their own work.
// Entries are never erased (the passes do not need it); iteration order is
// not exposed, so nothing can depend on pointer values.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_PTRMAP_H
#define ILK_SUPPORT_PTRMAP_H

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace ilk {

template <typename K, typename V> class PtrMap {
  static_assert(sizeof(K *) == sizeof(uintptr_t), "pointer keys only");

public:
  PtrMap() = default;
  explicit PtrMap(size_t N) { reserve(N); }

  /// Room for \p N entries without growing.
  void reserve(size_t N) {
    size_t Cap = 16;
    while (Cap < N * 2)
      Cap *= 2;
    if (Cap > Keys.size())
      rehash(Cap);
  }

  /// The value of \p Key, default-constructed when new.
  V &operator[](const K *Key) {
    if ((Count + 1) * 2 > Keys.size())
      rehash(Keys.empty() ? 16 : Keys.size() * 2);
    size_t I = slot(Key);
    if (!Keys[I]) {
      Keys[I] = Key;
      Vals[I] = V();
      ++Count;
    }
    return Vals[I];
  }

  /// The value of \p Key, or null.
  V *lookup(const K *Key) {
    if (Keys.empty())
      return nullptr;
    size_t I = slot(Key);
    return Keys[I] ? &Vals[I] : nullptr;
  }
  const V *lookup(const K *Key) const {
    return const_cast<PtrMap *>(this)->lookup(Key);
  }
  bool count(const K *Key) const { return lookup(Key) != nullptr; }
  /// Inserts unless present; true if inserted.
  bool insert(const K *Key, V Val) {
    size_t Before = Count;
    V &Slot = (*this)[Key];
    if (Count == Before)
      return false;
    Slot = std::move(Val);
    return true;
  }
  size_t size() const { return Count; }
  bool empty() const { return Count == 0; }

private:
  size_t slot(const K *Key) const {
    // Pointers are aligned: drop the low bits, then mix.
    uintptr_t H = reinterpret_cast<uintptr_t>(Key);
    H = (H >> 4) ^ (H >> 9);
    size_t Mask = Keys.size() - 1, I = size_t(H) & Mask;
    while (Keys[I] && Keys[I] != Key)
      I = (I + 1) & Mask;
    return I;
  }
  void rehash(size_t Cap) {
    std::vector<const K *> OldKeys(Cap, nullptr);
    std::vector<V> OldVals(Cap);
    OldKeys.swap(Keys);
    OldVals.swap(Vals);
    for (size_t I = 0; I < OldKeys.size(); ++I)
      if (OldKeys[I]) {
        size_t J = slot(OldKeys[I]);
        Keys[J] = OldKeys[I];
        Vals[J] = std::move(OldVals[I]);
      }
  }

  std::vector<const K *> Keys; ///< null = empty slot
  std::vector<V> Vals;
  size_t Count = 0;
};

/// A set of pointers.
template <typename K> class PtrSet {
public:
  void reserve(size_t N) { M.reserve(N); }
  /// True if \p Key was not in the set.
  bool insert(const K *Key) { return M.insert(Key, 1); }
  bool count(const K *Key) const { return M.count(Key); }
  size_t size() const { return M.size(); }

private:
  PtrMap<K, unsigned char> M; // not bool: std::vector<bool> is packed
};

} // namespace ilk

#endif // ILK_SUPPORT_PTRMAP_H
