#pragma once

/// @file
/// The terminal side of `mocam run`: every line of every child with its "[name] " prefix, the
/// coordinator's "progress: " lines as one line redrawn in place on a terminal (at most one
/// every few seconds otherwise), and the launcher's own "[mocam run] " messages. Each line
/// leaves in one write(2), so lines of different children never mix.

#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "services/launcher/process_supervisor.h"

namespace mocam::launcher {

class LaunchConsole {
 public:
  /// The prefix of a progress line ("progress: t = 12.5 s, ...").
  static constexpr std::string_view kProgressPrefix = "progress: ";

  struct Options {
    int out_fd = STDOUT_FILENO;
    int err_fd = STDERR_FILENO;
    /// Redraw progress in place with '\r' (and ANSI erase-line). nullopt: isatty(out_fd).
    std::optional<bool> tty;
    /// Without a terminal: at most one progress line per interval (the latest is printed at
    /// Finish() if it was skipped).
    std::chrono::milliseconds progress_interval{5000};
    /// On a terminal: at most one redraw per interval.
    std::chrono::milliseconds redraw_interval{100};
    /// The child whose kProgressPrefix lines are progress.
    std::string progress_child = "coordinator";
    /// The name in the launcher's own lines: "[mocam run] ...".
    std::string own_name = "mocam run";
  };

  LaunchConsole();
  explicit LaunchConsole(Options options);

  /// A child's line (a ProcessSupervisor::LineSink).
  void OnLine(const OutputLine& line);
  /// One of the launcher's own lines, "[own_name] text".
  void Message(std::string_view text, Stream stream = Stream::kStderr);
  /// Ends the progress display: on a terminal the last progress stays as a finished line;
  /// otherwise the latest skipped progress line is printed. Call before the final report.
  void Finish();

  /// Whether progress is redrawn in place (Options::tty, else isatty(out_fd)).
  bool tty() const { return tty_; }

 private:
  void WriteLine(Stream stream, std::string_view prefixed_line);
  void Progress(std::string_view prefixed_line);
  std::string FitToTerminal(std::string_view text) const;

  Options options_;
  bool tty_ = false;
  /// The progress text on screen (terminal), or empty.
  std::string shown_;
  /// The latest progress text not yet shown or printed.
  std::string pending_;
  std::optional<Clock::time_point> last_progress_;
};

}  // namespace mocam::launcher
