#pragma once
/// The first Problem evaluation of a solve that failed. An adapter records
/// every evaluation here and stops its backend on the first failure, in the
/// backend's own way (a callback that returns false, a forced stop); the
/// result tail then reports `error` with the failure's message.

#include <string>

#include "kleg/core/nlp/evaluation_status.h"

namespace kleg {

class EvaluationFailure {
 public:
  /// Keeps `status` if it is the first failure; returns whether it succeeded.
  bool record(const EvaluationStatus& status) {
    if (!status && !failed()) message_ = status.message();
    return status.ok();
  }
  bool failed() const { return !message_.empty(); }
  /// "evaluation failed: ..."; empty while nothing failed.
  const std::string& message() const { return message_; }

 private:
  std::string message_;
};

}  // namespace kleg
