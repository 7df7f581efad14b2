#pragma once
// A progress line for long work (datagen, training, evaluation) on stderr, redrawn at most ten
// times a second: "label [=====>    ]  45%  1234/2742  81.2/s  eta 17s".

#include <cstdint>
#include <string>

namespace anyact::core {

class Progress {
 public:
  Progress(std::string label, int64_t total);
  ~Progress();  // finishes the line
  void Update(int64_t done);

 private:
  void Draw(bool final);
  std::string label_;
  int64_t total_, done_ = 0;
  int64_t start_ns_, last_draw_ns_ = 0;
};

}  // namespace anyact::core
