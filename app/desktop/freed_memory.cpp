#include "app/desktop/freed_memory.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ks::desktop {

void limit_allocator_arenas() {
#if defined(__GLIBC__)
  mallopt(M_ARENA_MAX, 2);
#endif
}

void release_freed_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace ks::desktop
