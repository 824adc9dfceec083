#pragma once
/// The exit status of every kleg command (docs/cli.md).

namespace kleg::session {

enum ExitCode { kConverged = 0, kNotConverged = 1, kBadInput = 2 };

}  // namespace kleg::session
