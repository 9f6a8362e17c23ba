// How the parts of Session::apply report that an event cannot be carried out; apply() turns
// these into its ApplyResult, so that a handler can stop wherever it finds the problem.
#pragma once

#include <string>

namespace ballmouse::sculpt {

// A valid request the document cannot carry out now (nothing changed).
struct Refusal {
  std::string message;
};

// The event itself is wrong: bad arguments, an unreadable file, a failed save.
struct Failure {
  std::string message;
};

}  // namespace ballmouse::sculpt
