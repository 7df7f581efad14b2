#pragma once
// One logging facade for every process (spdlog underneath). Per-step paths use the rate-limited
// form so a flood of bad samples cannot flood the log.

#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace anyact::core {

enum class LogLevel { kDebug, kInfo, kWarn, kError };

// Names the process's logger and sets the level ("debug", "info", "warn", "error").
void InitLogging(std::string_view process_name, std::string_view level = "info");
void Log(LogLevel level, std::string_view message);
// Counts warnings and errors since start; test fixtures read it to fail on unexpected warnings.
uint64_t WarningCount();

template <typename... Args>
void LogInfo(fmt::format_string<Args...> f, Args&&... args) {
  Log(LogLevel::kInfo, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void LogWarn(fmt::format_string<Args...> f, Args&&... args) {
  Log(LogLevel::kWarn, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void LogError(fmt::format_string<Args...> f, Args&&... args) {
  Log(LogLevel::kError, fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void LogDebug(fmt::format_string<Args...> f, Args&&... args) {
  Log(LogLevel::kDebug, fmt::format(f, std::forward<Args>(args)...));
}

// Lets through at most one message per interval and reports how many were suppressed since.
class RateLimiter {
 public:
  explicit RateLimiter(int64_t interval_ns = 1'000'000'000) : interval_ns_(interval_ns) {}
  // True when a message may be logged now; *suppressed gets the count held back before it.
  bool Allow(uint64_t* suppressed);

 private:
  int64_t interval_ns_;
  std::atomic<int64_t> next_ns_{0};
  std::atomic<uint64_t> suppressed_{0};
};

}  // namespace anyact::core
