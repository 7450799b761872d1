// SPDX-License-Identifier: GPL-3.0-or-later
#include "loop/band_cache.h"

namespace pdm {

BandCache::Curves BandCache::getOrCompute(const std::string& key, const std::function<Curves()>& compute) {
  std::promise<Curves> promise;
  std::unique_lock<std::mutex> lock(mutex_);
  if (const auto it = bands_.find(key); it != bands_.end()) {
    ++hits_;
    const std::shared_future<Curves> known = it->second;
    lock.unlock();  // another thread may still be computing it
    return known.get();
  }
  bands_.emplace(key, promise.get_future().share());
  lock.unlock();
  try {
    Curves curves = compute();
    promise.set_value(curves);
    lock.lock();
    ++computed_;
    return curves;
  } catch (...) {
    promise.set_exception(std::current_exception());
    if (!lock.owns_lock()) lock.lock();
    bands_.erase(key);
    throw;
  }
}

long BandCache::computed() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return computed_;
}

long BandCache::hits() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

}  // namespace pdm
