#include "kleg/replan/freed_memory.h"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc
#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace kleg {

void keepFreedMemoryMapped() {
#ifdef __GLIBC__
  // Setting either also stops glibc from moving them with the blocks freed.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

}  // namespace kleg
