#pragma once
// Large buffers on transparent huge pages. Where the kernel leaves huge pages to madvise (as
// Debian does), every fresh 4 KiB page of a big buffer costs a page fault on first touch;
// opening the 54k-frame library touches about 400 MB that way, and on a virtual machine those
// faults took most of the time. Advising a buffer before its first touch makes it fault in
// 2 MiB pieces instead. Only a hint: without Linux or huge pages nothing changes.

#include <cstddef>
#include <string>
#include <vector>

namespace ks {

/// Asks for huge pages for the 2 MiB-aligned part of [data, data + bytes) (buffers below
/// 4 MiB are left alone).
void advise_huge_pages(void* data, size_t bytes);

/// Resizes `v` to `n` elements (added ones are copies of `value`), advising its storage first
/// when it has to grow.
template <class T>
void resize_on_huge_pages(std::vector<T>& v, size_t n, const T& value = T()) {
  if (n > v.capacity()) {
    std::vector<T> grown;
    grown.reserve(n);
    advise_huge_pages(grown.data(), n * sizeof(T));
    grown.assign(v.begin(), v.end());
    v.swap(grown);
  }
  v.resize(n, value);
}

/// The same for a byte string.
inline void resize_on_huge_pages(std::string& s, size_t n) {
  if (n > s.capacity()) {
    std::string grown;
    grown.reserve(n);
    advise_huge_pages(grown.data(), n);
    grown.assign(s);
    s.swap(grown);
  }
  s.resize(n);
}

}  // namespace ks
