#pragma once
/// How one evaluation of the Problem ended. Solvers evaluate from inside C
/// callbacks, where no exception may pass, so the evaluation path reports
/// instead of throwing (STYLE habit 8): a block that throws, a value that is
/// not finite, or a block that emits more or fewer derivative entries than
/// its pattern holds ends the evaluation with a failure that says where.

#include <string>

namespace kleg {

class [[nodiscard]] EvaluationStatus {
 public:
  enum class Kind {
    kOk,
    kNotFinite,   ///< a value is NaN or infinite (x itself may be)
    kThrew,       ///< a block threw: a bug in the block
    kEntryCount,  ///< a block broke its recorded pattern: a bug in the block
  };

  /// Success.
  EvaluationStatus() = default;
  /// A failure; the message is "evaluation failed: " + what.
  EvaluationStatus(Kind kind, const std::string& what) : kind_(kind), message_("evaluation failed: " + what) {}

  Kind kind() const { return kind_; }
  bool ok() const { return kind_ == Kind::kOk; }
  explicit operator bool() const { return ok(); }
  /// Empty on success.
  const std::string& message() const { return message_; }

 private:
  Kind kind_ = Kind::kOk;
  std::string message_;
};

}  // namespace kleg
