#pragma once
// Sharing a native object between Python threads. A bound call that releases the GIL marks its
// object busy for its duration (BusyGuard); every other bound call on that object first checks
// that it is idle (idle(obj)) and, if it is not, raises RuntimeError naming the class and the
// call it is busy in ("Gtsom: busy in step_many() on another thread") instead of racing with the
// C++ loop. Raise, not wait: a caller that wants to wait joins the other thread itself.
//
// Calls that hold the GIL cannot overlap each other, so only the GIL-free calls mark; the
// registry is touched with the GIL held (guards are made before the release and destroyed after
// the re-acquire), the mutex only makes that independent of the GIL. Success costs one lock and
// at most a few hash lookups; the message is built only when raising.
#include <pybind11/pybind11.h>

#include <initializer_list>
#include <mutex>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace gtsom_nav::bindings {

/// One object a GIL-free call works on: its address and its class name (for the message).
struct BusyObject {
  const void* address;
  const char* class_name;
};

namespace busy_detail {

struct Entry {
  const char* class_name;  // the busy object's class ("World")
  const char* owner;       // the class whose call it is part of ("Agent"), or nullptr
  const char* call;        // "rollout()"
};

struct Registry {
  std::mutex mutex;
  std::unordered_map<const void*, Entry> busy;
};

// One registry for the whole process: kept in pybind11's shared data, so that every extension
// module built with the same pybind11 (the test-only gtsom_nav._test_hooks) sees the one
// gtsom_nav._core checks. Looked up once, with the GIL held (every caller holds it).
inline Registry& registry() {
  static Registry& r = pybind11::get_or_create_shared_data<Registry>("gtsom_nav.busy_registry");
  return r;
}

[[noreturn]] inline void raise_busy(const Entry& e) {
  std::string msg = std::string(e.class_name) + ": busy in ";
  if (e.owner != nullptr) msg += std::string(e.owner) + ".";
  msg += std::string(e.call) + " on another thread";
  throw std::runtime_error(msg);
}

// With the registry locked: raises for the first busy object of the list.
inline void check_locked(const Registry& r, std::initializer_list<const void*> objects) {
  if (r.busy.empty()) return;
  for (const void* p : objects) {
    const auto it = r.busy.find(p);
    if (it != r.busy.end()) raise_busy(it->second);
  }
}

}  // namespace busy_detail

/// Raises RuntimeError when any of `objects` is inside a GIL-free call (on another thread).
inline void require_idle(std::initializer_list<const void*> objects) {
  auto& r = busy_detail::registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  busy_detail::check_locked(r, objects);
}

/// The objects a call on a T depends on: the T alone by default. A class that holds others a
/// Python caller can reach on their own (an Agent's live world and mapper) specializes this to
/// check those too, so a call on the whole raises while a part is busy.
template <class T>
struct BusyParts {
  static void require_idle(const T& obj) { bindings::require_idle({&obj}); }
};

/// `obj`, after checking that it (and its parts, BusyParts) is idle: `idle(g).step(x)`.
template <class T>
T& idle(T& obj) {
  BusyParts<std::remove_const_t<T>>::require_idle(obj);
  return obj;
}

/// Marks objects busy for the guard's lifetime (a GIL-free call), or raises, marking nothing,
/// when one of them already is. Make it before releasing the GIL, so that it ends after the
/// GIL is taken back.
class BusyGuard {
 public:
  /// `object` of class `class_name` busy in `call` ("step_many()"); `parts`, objects reachable
  /// from it on their own (an Agent's world), busy in "<class_name>.<call>" ("Agent.run()").
  BusyGuard(const void* object, const char* class_name, const char* call,
            std::initializer_list<BusyObject> parts = {}) {
    auto& r = busy_detail::registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    busy_detail::check_locked(r, {object});
    for (const BusyObject& p : parts) busy_detail::check_locked(r, {p.address});
    marked_.reserve(1 + parts.size());
    r.busy.emplace(object, busy_detail::Entry{class_name, nullptr, call});
    marked_.push_back(object);
    for (const BusyObject& p : parts) {
      // A part listed twice (or equal to the object) is marked once.
      if (r.busy.emplace(p.address, busy_detail::Entry{p.class_name, class_name, call}).second)
        marked_.push_back(p.address);
    }
  }
  ~BusyGuard() {
    auto& r = busy_detail::registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    for (const void* p : marked_) r.busy.erase(p);
  }
  BusyGuard(const BusyGuard&) = delete;
  BusyGuard& operator=(const BusyGuard&) = delete;

 private:
  std::vector<const void*> marked_;
};

/// A member function as a bound callable that first checks the object is idle: what
/// `.def("n", &C::n)` binds, guarded: `.def("n", guarded(&C::n))`.
template <class C, class R, class... A>
auto guarded(R (C::*f)(A...)) {
  return [f](C& c, A... a) -> R { return (idle(c).*f)(std::forward<A>(a)...); };
}
template <class C, class R, class... A>
auto guarded(R (C::*f)(A...) const) {
  return [f](const C& c, A... a) -> R { return (idle(c).*f)(std::forward<A>(a)...); };
}

}  // namespace gtsom_nav::bindings
