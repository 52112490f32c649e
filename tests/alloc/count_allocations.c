/* LD_PRELOAD'ed into a service by the allocation test: forwards every
 * allocation to glibc and counts, per thread, the calls that allocate
 * (malloc, calloc, realloc, the aligned ones). A service that finds
 * windpitch_allocations_in_this_thread (services/common/allocation_watch.hpp)
 * reports how many its per-sample loop made after start-up, and how many of
 * those the DDS vendor's library made (inside write and take): once a thread
 * has asked, each of its allocations is put down to the first caller on its
 * stack outside the C and C++ runtimes. */

#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <execinfo.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
extern void* __libc_memalign(size_t, size_t);
extern void __libc_free(void*);

static __thread unsigned long long allocations, by_vendor;
static __thread int watched, inside;
static int backtraces_left = -1; /* WINDPITCH_ALLOCATION_BACKTRACES=N: the stacks of the first N of ours */

unsigned long long windpitch_allocations_in_this_thread(void) {
  watched = 1;
  return allocations;
}

unsigned long long windpitch_vendor_allocations_in_this_thread(void) { return by_vendor; }

static int contains(const char* path, const char* part) { return path != NULL && strstr(path, part) != NULL; }

static int is_runtime(const char* path) {
  return contains(path, "libcount_allocations") || contains(path, "/libc.so") || contains(path, "libstdc++") ||
         contains(path, "libgcc_s");
}

static int is_vendor(const char* path) {
  return contains(path, "libddsc") || contains(path, "libfastrtps") || contains(path, "libfastcdr") ||
         contains(path, "libfoonathan");
}

/* backtrace() loads libgcc on its first call, allocating: done once here,
 * and the counter's own allocations (inside) are never counted. */
__attribute__((constructor)) static void load_unwinder(void) {
  void* frame[1];
  inside = 1;
  backtrace(frame, 1);
  inside = 0;
}

static void count(void) {
  if (inside) return;
  ++allocations;
  if (!watched) return;
  inside = 1;
  void* frames[32];
  const int depth = backtrace(frames, 32);
  int vendor = 0;
  for (int i = 1; i < depth; ++i) {
    Dl_info where;
    if (dladdr(frames[i], &where) == 0 || is_runtime(where.dli_fname)) continue;
    vendor = is_vendor(where.dli_fname);
    break;
  }
  if (vendor) {
    ++by_vendor;
  } else {
    if (backtraces_left < 0) {
      const char* n = getenv("WINDPITCH_ALLOCATION_BACKTRACES");
      backtraces_left = n != NULL ? atoi(n) : 0;
    }
    if (backtraces_left > 0) {
      --backtraces_left;
      static const char head[] = "allocation after start-up:\n";
      if (write(2, head, sizeof head - 1) > 0) backtrace_symbols_fd(frames, depth, 2);
    }
  }
  inside = 0;
}

void* malloc(size_t n) {
  count();
  return __libc_malloc(n);
}

void* calloc(size_t items, size_t n) {
  count();
  return __libc_calloc(items, n);
}

void* realloc(void* p, size_t n) {
  count();
  return __libc_realloc(p, n);
}

void free(void* p) { __libc_free(p); }

void* memalign(size_t alignment, size_t n) {
  count();
  return __libc_memalign(alignment, n);
}

void* aligned_alloc(size_t alignment, size_t n) {
  count();
  return __libc_memalign(alignment, n);
}

int posix_memalign(void** out, size_t alignment, size_t n) {
  count();
  void* p = __libc_memalign(alignment, n);
  if (p == NULL) return ENOMEM;
  *out = p;
  return 0;
}
