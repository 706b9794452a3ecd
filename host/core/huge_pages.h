// huge_pages.h — large buffers backed by transparent huge pages.
//
// A buffer of hundreds of MiB (a 2M-triangle mesh's BLAS, triangles and
// attributes) written for the first time costs one page fault per 4 KiB page
// the kernel maps: for ~500 MB that is ~125,000 faults, more time than filling
// the memory. Backed by 2 MiB pages it takes ~250. Linux maps them only where
// a region is advised (MADV_HUGEPAGE) and /sys/kernel/mm/transparent_hugepage
// is `madvise` or `always`; Embree advises its build memory the same way
// (common/sys/alloc.cpp, os_advise). Elsewhere the advice is a no-op.
#pragma once

#include <cstddef>
#include <iterator>
#include <vector>

namespace vkray {

/// Advises the 2 MiB-aligned part of [data, data + bytes) for transparent huge
/// pages, before its first write; below 4 MiB it does nothing. Contents and
/// addresses are unchanged; a kernel that refuses the advice is ignored.
void advise_huge_pages(const void* data, size_t bytes);

/// `v.reserve(n)` in one allocation advised for huge pages (the elements
/// already in `v` moved there); nothing when `v` already holds room for n.
template <class T> void reserve_huge(std::vector<T>& v, size_t n) {
  if (n <= v.capacity()) return;
  std::vector<T> grown;
  grown.reserve(n);
  advise_huge_pages(grown.data(), n * sizeof(T));
  grown.insert(grown.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  v.swap(grown);
}

} // namespace vkray
