#include "blockflow/engine/signal_ref.h"

#include <cctype>

namespace blockflow {

std::string SignalRef::ToString() const {
  return block + "." + port + (index >= 0 ? "[" + std::to_string(index) + "]" : "");
}

std::optional<SignalRef> ParseSignalRef(std::string_view text, std::string* why) {
  auto fail = [&](const std::string& what) -> std::optional<SignalRef> {
    if (why) *why = "'" + std::string(text) + "': " + what;
    return std::nullopt;
  };
  std::string_view path = text;
  SignalRef ref;
  if (const size_t open = text.find('['); open != std::string_view::npos) {
    if (text.back() != ']' || text.find('[', open + 1) != std::string_view::npos)
      return fail("expected block.port[i], with one index in brackets at the end");
    const std::string_view digits = text.substr(open + 1, text.size() - open - 2);
    if (digits.empty()) return fail("the index in brackets is empty");
    long long value = 0;
    for (char c : digits) {
      if (!std::isdigit(static_cast<unsigned char>(c)))
        return fail("the index must be a whole number >= 0, got '" + std::string(digits) + "'");
      value = value * 10 + (c - '0');
      if (value > 2147483647LL) return fail("the index is too large");
    }
    ref.index = static_cast<int>(value);
    path = text.substr(0, open);
  } else if (text.find(']') != std::string_view::npos) {
    return fail("a ']' without its '['");
  }
  const size_t dot = path.rfind('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == path.size())
    return fail("expected block.port (or block.port[i])");
  for (char c : path)
    if (std::isspace(static_cast<unsigned char>(c)) || std::iscntrl(static_cast<unsigned char>(c)))
      return fail("a name has no spaces");
  ref.block = std::string(path.substr(0, dot));
  ref.port = std::string(path.substr(dot + 1));
  return ref;
}

SignalRef ResolveAlias(const std::map<std::string, std::string>& aliases, SignalRef ref) {
  auto it = aliases.find(ref.block + "." + ref.port);
  if (it == aliases.end()) return ref;
  const size_t dot = it->second.rfind('.');
  ref.block = it->second.substr(0, dot);
  ref.port = it->second.substr(dot + 1);
  return ref;
}

}  // namespace blockflow
