// The project's line-oriented text files, read one way (issue 12): the INI options files
// (utils/options.cpp), motion's .pos keyframe files (motion/generator/PosFile.cpp), the
// simulator's scenarios (utils/simulator/Scenario.cpp) and the GameController's game scripts
// (utils/gamecontroller/GameScript.cpp). Each line is numbered from 1 (blank and comment lines
// count), its comment and surrounding blanks are removed, blank lines are skipped, and every
// error a parser raises names "file:line: ...". The parsers keep their own grammars and error
// types; this holds what they had each written for themselves.
// Header-only, in robot/utils, so both runswift and the workstation tools include it (robot/
// must not include utils/).
#pragma once

#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace text {

inline constexpr std::string_view kBlanks = " \t\r\v\f";  // CR: files written on Windows too

// `s` without leading and trailing blanks.
inline std::string_view trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(kBlanks);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kBlanks) - b + 1);
}

// The blank-separated words of `s`.
inline std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    i = s.find_first_not_of(kBlanks, i);
    if (i == std::string_view::npos) break;
    const std::size_t end = std::min(s.find_first_of(kBlanks, i), s.size());
    out.push_back(s.substr(i, end - i));
    i = end;
  }
  return out;
}

class LineTokenizer {
 public:
  enum class Comments {
    Anywhere,   // a comment character starts a comment wherever it is (.pos, scenarios, scripts)
    WholeLine,  // only a line whose first non-blank character is one is a comment (INI: values may hold '#')
  };

  // `text` must outlive the tokenizer; `name` is the file's path as errors should show it.
  LineTokenizer(std::string_view text, std::string name, std::string_view commentChars = "#",
                Comments comments = Comments::Anywhere)
      : text_(text), name_(std::move(name)), commentChars_(commentChars), comments_(comments) {}

  // Moves to the next line that holds more than blanks and a comment; false at the end.
  bool next() {
    while (pos_ <= text_.size()) {
      const std::size_t nl = text_.find('\n', pos_);
      std::string_view raw = text_.substr(pos_, nl == std::string_view::npos ? std::string_view::npos : nl - pos_);
      pos_ = nl == std::string_view::npos ? text_.size() + 1 : nl + 1;
      if (nl == std::string_view::npos && raw.empty()) return false;  // after the last newline
      ++number_;
      if (comments_ == Comments::Anywhere) {
        if (const auto c = raw.find_first_of(commentChars_); c != std::string_view::npos) raw = raw.substr(0, c);
        line_ = trimmed(raw);
      } else {
        line_ = trimmed(raw);
        if (!line_.empty() && commentChars_.find(line_.front()) != std::string_view::npos) line_ = {};
      }
      if (!line_.empty()) return true;
    }
    return false;
  }

  int number() const { return number_; }         // of the current line, from 1
  std::string_view line() const { return line_; }  // without comment and surrounding blanks
  std::vector<std::string_view> words() const { return text::words(line_); }
  const std::string& name() const { return name_; }
  std::string where() const { return name_ + ":" + std::to_string(number_); }
  // "file:line: what", for the parser's own error type.
  std::string error(std::string_view what) const { return where() + ": " + std::string(what); }

 private:
  std::string_view text_;
  std::string name_;
  std::string_view commentChars_;
  Comments comments_;
  std::size_t pos_ = 0;
  int number_ = 0;
  std::string_view line_;
};

}  // namespace text
