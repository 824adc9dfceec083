#pragma once
/// What a command leaves to the end of the process. A prepared problem is
/// thousands of small allocations; the process ends right after the
/// command, and the operating system takes its memory back at once, so
/// freeing them one by one first is time spent on nothing (compilers leave
/// their syntax trees the same way). What is kept stays reachable, so a leak
/// checker reports nothing.

#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace kleg::cli {

template <class T>
void keepUntilExit(T&& object) {
  static auto* const kept = new std::vector<std::shared_ptr<void>>();
  kept->push_back(std::make_shared<std::decay_t<T>>(std::forward<T>(object)));
}

}  // namespace kleg::cli
