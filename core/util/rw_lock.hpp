// A readers-writer lock that lets a waiting writer in before new readers (glibc's
// PTHREAD_RWLOCK_PREFER_WRITER_NONRECURSIVE_NP): solver threads that read a bound in short,
// back-to-back sections would otherwise keep a thread that wants to add to it waiting. Elsewhere
// it is std::shared_mutex. Off (`enabled = false`), locking does nothing: one thread, no cost.
#pragma once
#include <pthread.h>

#include <shared_mutex>

namespace aspectlab {

class RwLock {
 public:
  explicit RwLock(bool enabled = true) : enabled_(enabled) {
#if defined(__GLIBC__)
    pthread_rwlockattr_t a;
    pthread_rwlockattr_init(&a);
    pthread_rwlockattr_setkind_np(&a, PTHREAD_RWLOCK_PREFER_WRITER_NONRECURSIVE_NP);
    pthread_rwlock_init(&lock_, &a);
    pthread_rwlockattr_destroy(&a);
#endif
  }
  ~RwLock() {
#if defined(__GLIBC__)
    pthread_rwlock_destroy(&lock_);
#endif
  }
  RwLock(const RwLock&) = delete;
  RwLock& operator=(const RwLock&) = delete;

  void lock() {
    if (!enabled_) return;
#if defined(__GLIBC__)
    pthread_rwlock_wrlock(&lock_);
#else
    m_.lock();
#endif
  }
  void unlock() {
    if (!enabled_) return;
#if defined(__GLIBC__)
    pthread_rwlock_unlock(&lock_);
#else
    m_.unlock();
#endif
  }
  void lock_shared() {
    if (!enabled_) return;
#if defined(__GLIBC__)
    pthread_rwlock_rdlock(&lock_);
#else
    m_.lock_shared();
#endif
  }
  void unlock_shared() {
    if (!enabled_) return;
#if defined(__GLIBC__)
    pthread_rwlock_unlock(&lock_);
#else
    m_.unlock_shared();
#endif
  }

 private:
  bool enabled_;
#if defined(__GLIBC__)
  pthread_rwlock_t lock_;
#else
  std::shared_mutex m_;
#endif
};

}  // namespace aspectlab
