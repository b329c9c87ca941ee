#include "option_checks.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <vector>

#include "dvp/base/printable.hpp"

namespace dvp::cli {
namespace {

constexpr const char* kValidatorName = "dvp-number";

// What the user typed, as it appears in a message: escaped, and cut short if long (a
// 400-digit number says nothing more than its first 24 characters).
std::string shown(std::string_view text) {
  if (text.empty()) return "nothing";
  constexpr std::size_t kMax = 24;
  if (text.size() <= kMax) return escape_control(text);
  return escape_control(text.substr(0, kMax)) + "...";
}

// Beyond this an upper bound is the type's limit, not a real one: say ">= min".
constexpr std::int64_t kNoRealMax = std::numeric_limits<std::int32_t>::max();

std::string whole_range_text(std::int64_t min, std::int64_t max) {
  return max >= kNoRealMax ? fmt::format(">= {}", min) : fmt::format("in {}..{}", min, max);
}

}  // namespace

CLI::Validator whole_number(std::int64_t min, std::int64_t max) {
  const std::string range = whole_range_text(min, max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        std::int64_t v = 0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (r.ptr == end && r.ec == std::errc() && v >= min && v <= max) return {};
        std::string message = fmt::format("expected a whole number {}, got {}", range, shown(text));
        const bool too_large =
            (r.ptr == end && r.ec == std::errc::result_out_of_range && text[0] != '-') ||
            (r.ptr == end && r.ec == std::errc() && v > max);
        if (too_large && max >= kNoRealMax) message += fmt::format(" (at most {})", max);
        return message;
      },
      max >= kNoRealMax ? fmt::format(">={}", min) : fmt::format("{}..{}", min, max),
      kValidatorName);
}

CLI::Validator finite_number(double min, double max) {
  const std::string range = fmt::format("in {}..{}", min, max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        double v = 0.0;
        const char* end = text.data() + text.size();
        const auto r = std::from_chars(text.data(), end, v);
        if (r.ptr == end && r.ec == std::errc() && std::isfinite(v) && v >= min && v <= max)
          return {};
        return fmt::format("expected a finite number {}, got {}", range, shown(text));
      },
      fmt::format("{}..{}", min, max), kValidatorName);
}

void require_checked_numbers(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    const bool numeric = type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0 ||
                         type.rfind("FLOAT", 0) == 0 || type.rfind("NUMBER", 0) == 0;
    if (!numeric) continue;
    try {
      opt->get_validator(kValidatorName);
    } catch (const CLI::OptionNotFound&) {
      throw std::logic_error(
          fmt::format("{} {} takes a number without whole_number() or finite_number()",
                      app.get_name().empty() ? "dvp" : app.get_name(), opt->get_name()));
    }
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    require_checked_numbers(*sub);
}

namespace {

// The last subcommand the parser entered when it stopped (or `app`).
const CLI::App& deepest(const CLI::App& app) {
  const CLI::App* at = &app;
  while (!at->get_subcommands().empty()) at = at->get_subcommands().back();
  return *at;
}

// "dvp golden diff": the subcommands the parser had entered when it stopped.
std::string command_path(const CLI::App& app) {
  std::string path = "dvp";
  const CLI::App* at = &app;
  while (!at->get_subcommands().empty()) {
    at = at->get_subcommands().back();
    path += " " + at->get_name();
  }
  return path;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + shown(w);
  return out;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}
bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// CLI11's wording, reworded as "WHERE: problem". Recognised by the message (CLI11 names
// some errors after the subcommand that raised them, not their kind).
std::string reword(const CLI::App& app, std::string_view msg) {
  const std::string help = fmt::format("see {} --help", command_path(app));
  {
    // "Could not convert: NAME = VALUE", "The value VALUE is not an allowed value for NAME"
    if (starts_with(msg, "Could not convert: ")) {
      msg.remove_prefix(std::string_view("Could not convert: ").size());
      const auto eq = msg.find(" = ");
      if (eq != std::string_view::npos) {
        return fmt::format("{}: cannot read {}", msg.substr(0, eq), shown(msg.substr(eq + 3)));
      }
    }
    constexpr std::string_view kValue = "The value ", kNotAllowed = " is not an allowed value for ";
    if (starts_with(msg, kValue) && msg.find(kNotAllowed) != std::string_view::npos) {
      const auto at = msg.find(kNotAllowed);
      return fmt::format("{}: {} is not an allowed value", msg.substr(at + kNotAllowed.size()),
                         shown(msg.substr(kValue.size(), at - kValue.size())));
    }
  }
  {
    if (msg == "A subcommand is required") {
      const std::vector<std::string> left = deepest(app).remaining();
      if (!left.empty()) return fmt::format("{}: unknown command ({})", shown(left.front()), help);
      return fmt::format("expected a command ({})", help);
    }
    if (ends_with(msg, " is required") &&
        msg.find(' ') == msg.size() - std::string_view(" is required").size()) {
      return fmt::format("{}: required ({})", msg.substr(0, msg.find(' ')), help);
    }
  }
  {
    for (const std::string_view lead : {"The following argument was not expected: ",
                                        "The following arguments were not expected: "}) {
      if (starts_with(msg, lead)) {
        msg.remove_prefix(lead.size());
        const std::vector<std::string> left = deepest(app).remaining();
        return fmt::format("{}: unexpected argument{} ({})",
                           left.empty() ? std::string(msg) : joined(left),
                           left.size() > 1 ? "s" : "", help);
      }
    }
  }
  {
    // "NAME: 1 required INT:>=0 missing"
    const auto colon = msg.find(": ");
    if (colon != std::string_view::npos && ends_with(msg, " missing") &&
        msg.find(" required ", colon) != std::string_view::npos) {
      return fmt::format("{}: expected a value after it", msg.substr(0, colon));
    }
  }
  return std::string(msg);
}

}  // namespace

std::string parse_error_line(const CLI::App& app, const CLI::ParseError& error) {
  std::string msg = error.what();
  // Some CLI11 messages span lines; the line we print does not.
  for (char& c : msg) {
    if (c == '\n') c = ' ';
  }
  while (!msg.empty() && msg.back() == ' ') msg.pop_back();
  return escape_control(reword(app, msg));
}

}  // namespace dvp::cli
