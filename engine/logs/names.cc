#include "blockflow/engine/logs/names.h"

#include <array>
#include <cstdio>

namespace blockflow {

namespace {

// "NAME[k]" -> NAME and k; false for any other column.
bool SplitIndexed(const std::string& column, std::string& name, long& index) {
  if (column.size() < 4 || column.back() != ']') return false;
  const size_t open = column.rfind('[');
  if (open == std::string::npos || open == 0 || open + 2 >= column.size()) return false;
  index = 0;
  for (size_t i = open + 1; i + 1 < column.size(); ++i) {
    const char c = column[i];
    if (c < '0' || c > '9' || index > 100000000) return false;
    index = index * 10 + (c - '0');
  }
  name = column.substr(0, open);
  return true;
}

bool IsAsciiLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool IsIdentifierChar(char c) { return IsAsciiLetter(c) || (c >= '0' && c <= '9') || c == '_'; }

bool IsMatlabKeyword(const std::string& name) {
  static const std::array<const char*, 20> kKeywords = {
      "break", "case", "catch", "classdef", "continue", "else", "elseif", "end", "for", "function",
      "global", "if", "otherwise", "parfor", "persistent", "return", "spmd", "switch", "try", "while"};
  for (const char* k : kKeywords)
    if (name == k) return true;
  return false;
}

}  // namespace

std::vector<LoggedSignal> GroupSignals(const std::vector<std::string>& columns) {
  std::vector<LoggedSignal> signals;
  std::string name;
  long index = 0;
  for (size_t c = 0; c < columns.size(); ++c) {
    const bool indexed = SplitIndexed(columns[c], name, index);
    LoggedSignal* last = signals.empty() ? nullptr : &signals.back();
    if (indexed && last && last->name == name && index == last->width && last->first + last->width == int(c)) {
      ++last->width;
      continue;
    }
    if (indexed && index == 0) signals.push_back({name, static_cast<int>(c), 1});
    else signals.push_back({columns[c], static_cast<int>(c), 1});
  }
  return signals;
}

std::string MatlabIdentifier(std::string_view text) {
  std::string out;
  bool in_run = false;  // inside a run of characters that became '_'
  for (char c : text) {
    if (IsIdentifierChar(c)) {
      out += c;
      in_run = false;
    } else if (!in_run) {
      out += '_';
      in_run = true;
    }
  }
  if (out.empty() || !IsAsciiLetter(out[0]) || IsMatlabKeyword(out)) out.insert(out.begin(), 'x');
  if (out.size() > kMatlabNameMax) out.resize(kMatlabNameMax);
  return out;
}

std::string MatlabNames::Unique(std::string_view text) {
  const std::string stem = MatlabIdentifier(text);
  std::string name = stem;
  for (int k = 2; used_.count(name); ++k) {
    const std::string suffix = "_" + std::to_string(k);
    name = stem.substr(0, kMatlabNameMax - suffix.size()) + suffix;
  }
  used_.insert(name);
  return name;
}

std::string Hdf5LinkName(std::string_view text) {
  if (text.empty()) return "%";
  std::string out;
  auto escape = [&out](char c) {
    char buf[4];
    std::snprintf(buf, sizeof buf, "%%%02X", static_cast<unsigned char>(c));
    out += buf;
  };
  const bool special = text == "." || text == ".." || text == "t";
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%' || c == '/' || c == '\0' || (special && i == 0)) escape(c);
    else out += c;
  }
  return out;
}

}  // namespace blockflow
