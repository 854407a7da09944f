// The one reader of "block.port" and "block.port[i]" (and of the same form
// for parameters, "block.param[i]"): used wherever a file or the command
// line names a signal or a parameter, so that every place accepts and
// refuses the same texts.
//
// The block is everything before the last '.', so that a subsystem's block
// ("roll/ctrl.u") needs no quoting; the index is a plain decimal number
// (no sign, no spaces), below 2^31.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace blockflow {

struct SignalRef {
  std::string block;
  std::string port;  // or the parameter
  int index = -1;    // -1: no index (every channel)

  // "block.port" or "block.port[i]".
  std::string ToString() const;
};

// Parses `text`; on failure returns nothing and, when `why` is given, says
// what is wrong ("'x.y[abc]': the index must be a number >= 0").
std::optional<SignalRef> ParseSignalRef(std::string_view text, std::string* why = nullptr);

// A signal named through an alias, "INSTANCE.name" -> "block.port" (a
// subsystem's exposed outputs, LoadedDiagram::exposed_outputs), as the
// port it stands for, its index kept; any other name as it is.
SignalRef ResolveAlias(const std::map<std::string, std::string>& aliases, SignalRef ref);

}  // namespace blockflow
