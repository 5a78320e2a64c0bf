// What a reduction has to say beside its result: a run analysed although
// unfinished, a member skipped and why, members pooled although they
// differ, a log done. The libraries add lines; the program decides where
// they go (reanalysis/app prints each as it comes, so that a long ensemble
// shows its progress), and a library never writes to a terminal itself.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace grainlog::reanalysis {

class Notes {
 public:
  Notes() = default;  // keeps the lines (lines())
  explicit Notes(std::function<void(const std::string&)> say) : say_(std::move(say)) {}

  void add(std::string line) {
    if (say_)
      say_(line);
    else
      lines_.push_back(std::move(line));
  }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::function<void(const std::string&)> say_;
  std::vector<std::string> lines_;
};

}  // namespace grainlog::reanalysis
