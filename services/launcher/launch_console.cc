#include "services/launcher/launch_console.h"

#include <sys/ioctl.h>

namespace mocam::launcher {
namespace {

/// Clears the terminal line the cursor is on and returns to its start.
constexpr std::string_view kClearLine = "\r\x1b[K";
constexpr std::size_t kDefaultColumns = 80;

std::string Prefixed(std::string_view name, std::string_view text) {
  std::string line;
  line.reserve(name.size() + text.size() + 3);
  line += '[';
  line += name;
  line += "] ";
  line += text;
  return line;
}

}  // namespace

LaunchConsole::LaunchConsole() : LaunchConsole(Options{}) {}

LaunchConsole::LaunchConsole(Options options)
    : options_(std::move(options)), tty_(options_.tty.value_or(::isatty(options_.out_fd) == 1)) {}

void LaunchConsole::OnLine(const OutputLine& line) {
  const std::string text = Prefixed(line.child, line.text);
  if (line.child == options_.progress_child &&
      line.text.substr(0, kProgressPrefix.size()) == kProgressPrefix) {
    Progress(text);
  } else {
    WriteLine(line.stream, text);
  }
}

void LaunchConsole::Message(std::string_view text, Stream stream) {
  WriteLine(stream, Prefixed(options_.own_name, text));
}

void LaunchConsole::WriteLine(Stream stream, std::string_view prefixed_line) {
  std::string line(prefixed_line);
  line += '\n';
  if (!tty_ || shown_.empty()) {
    WriteAll(stream == Stream::kStdout ? options_.out_fd : options_.err_fd, line);
    return;
  }
  // The line takes the progress line's place; the progress is drawn again below it.
  const std::string redraw = std::string(kClearLine) + FitToTerminal(shown_);
  if (stream == Stream::kStdout) {
    WriteAll(options_.out_fd, std::string(kClearLine) + line + redraw);
  } else {
    WriteAll(options_.out_fd, kClearLine);
    WriteAll(options_.err_fd, line);
    WriteAll(options_.out_fd, redraw);
  }
}

void LaunchConsole::Progress(std::string_view prefixed_line) {
  const Clock::time_point now = Clock::now();
  const auto interval = tty_ ? options_.redraw_interval : options_.progress_interval;
  if (last_progress_ && now - *last_progress_ < interval) {
    pending_ = std::string(prefixed_line);
    return;
  }
  last_progress_ = now;
  pending_.clear();
  if (tty_) {
    shown_ = std::string(prefixed_line);
    WriteAll(options_.out_fd, std::string(kClearLine) + FitToTerminal(shown_));
  } else {
    WriteAll(options_.out_fd, std::string(prefixed_line) + "\n");
  }
}

void LaunchConsole::Finish() {
  if (tty_) {
    if (!pending_.empty()) {
      shown_ = pending_;
      WriteAll(options_.out_fd, std::string(kClearLine) + FitToTerminal(shown_));
    }
    if (!shown_.empty()) WriteAll(options_.out_fd, "\n");
  } else if (!pending_.empty()) {
    WriteAll(options_.out_fd, pending_ + "\n");
  }
  shown_.clear();
  pending_.clear();
  last_progress_.reset();
}

std::string LaunchConsole::FitToTerminal(std::string_view text) const {
  // A line that wraps cannot be redrawn with '\r': cut it to the width, at a UTF-8 boundary
  // (bytes ≥ columns, so the cut is conservative for multi-byte characters).
  std::size_t columns = kDefaultColumns;
  winsize ws{};
  if (::ioctl(options_.out_fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) columns = ws.ws_col;
  const std::size_t limit = columns > 1 ? columns - 1 : columns;
  if (text.size() <= limit) return std::string(text);
  std::size_t cut = limit;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0U) == 0x80U) --cut;
  return std::string(text.substr(0, cut));
}

}  // namespace mocam::launcher
