#pragma once
// The desktop program gives the memory of a replaced library back to the system. A reopened
// project or a new analysis frees hundreds of MB that the background jobs allocated; glibc keeps
// such memory in each thread's arena for reuse, so without this the resident size of a long
// session climbed with every reopen (the soak, benchmarks/soak.sh, measured +66 % in 10 min).

namespace ks::desktop {

/// Limits the allocator to two arenas (one a core here), so that freed memory is reused across
/// threads rather than held per thread. Call first thing in main.
void limit_allocator_arenas();

/// Returns freed memory of every arena to the system; call after large data was dropped.
void release_freed_memory();

}  // namespace ks::desktop
