#pragma once
// How the module calls into boomsim: without the GIL, and so that Ctrl-C still stops a run.

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>

namespace boomsim_py {

/// Whether the calling thread is the interpreter's main thread, the one Python runs its signal
/// handlers on (set at import by set_main_thread).
bool on_main_thread();
void set_main_thread(unsigned long thread_ident);

/// Calls fn(stop) with the GIL released, stop being a flag that boomsim's run loop reads (the
/// RunOptions::interrupt of a run). On the interpreter's main thread fn runs on a thread of its own
/// while the main thread waits, looking every 0.1 s for a signal (PyErr_CheckSignals, with the GIL
/// taken for that moment only): Ctrl-C sets the flag, which stops a run within about 0.1 s of its
/// simulated time, and once fn has returned or thrown, the KeyboardInterrupt (or whatever the
/// signal's handler raised) is raised in place of its result. On another thread fn runs there, with
/// the GIL released (Python's signals are only handled on the main thread). fn must not touch
/// Python objects. Exceptions that fn throws are rethrown with the GIL held, for pybind11's
/// translators.
template <class F>
auto call_without_gil(F&& fn) -> std::invoke_result_t<F, const std::atomic<bool>*> {
  namespace py = pybind11;
  using R = std::invoke_result_t<F, const std::atomic<bool>*>;
  static_assert(!std::is_void_v<R>, "fn returns a value");
  std::atomic<bool> stop{false};
  if (!on_main_thread()) {
    py::gil_scoped_release release;
    return fn(&stop);
  }
  std::optional<R> result;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  bool signalled = false;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result.emplace(fn(&stop));
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      cv.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) {
      if (signalled) {
        continue;
      }
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
          signalled = true;  // the signal's exception is now pending on this thread
          stop.store(true);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (signalled) {
    throw py::error_already_set();
  }
  if (error) {
    std::rethrow_exception(error);
  }
  return std::move(*result);
}

}  // namespace boomsim_py
