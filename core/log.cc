#include "core/log.h"

#include <memory>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "core/clock.h"

namespace anyact::core {
namespace {

std::atomic<uint64_t> g_warnings{0};

std::shared_ptr<spdlog::logger>& Logger() {
  static std::shared_ptr<spdlog::logger> logger = spdlog::stderr_color_mt("anyact");
  return logger;
}

}  // namespace

void InitLogging(std::string_view process_name, std::string_view level) {
  auto& logger = Logger();
  logger->set_pattern(fmt::format("[%H:%M:%S.%e] [{}] [%^%l%$] %v", process_name));
  logger->set_level(spdlog::level::from_str(std::string(level)));
}

void Log(LogLevel level, std::string_view message) {
  switch (level) {
    case LogLevel::kDebug:
      Logger()->debug(message);
      break;
    case LogLevel::kInfo:
      Logger()->info(message);
      break;
    case LogLevel::kWarn:
      g_warnings.fetch_add(1, std::memory_order_relaxed);
      Logger()->warn(message);
      break;
    case LogLevel::kError:
      g_warnings.fetch_add(1, std::memory_order_relaxed);
      Logger()->error(message);
      break;
  }
}

uint64_t WarningCount() { return g_warnings.load(std::memory_order_relaxed); }

bool RateLimiter::Allow(uint64_t* suppressed) {
  const int64_t now = SteadyNs();
  int64_t next = next_ns_.load(std::memory_order_relaxed);
  if (now >= next && next_ns_.compare_exchange_strong(next, now + interval_ns_)) {
    *suppressed = suppressed_.exchange(0);
    return true;
  }
  suppressed_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

}  // namespace anyact::core
