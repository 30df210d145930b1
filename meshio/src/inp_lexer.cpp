#include "inp_lexer.hpp"

#include "meshio/huge_pages.hpp"
#include "meshio/input_limits.hpp"
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wvbi::meshio::inp {

namespace {

constexpr std::size_t max_include_depth = 32;

bool is_blank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s, std::size_t& lead) {
  lead = 0;
  while (lead < s.size() && is_blank(s[lead])) ++lead;
  std::size_t end = s.size();
  while (end > lead && is_blank(s[end - 1])) --end;
  return s.substr(lead, end - lead);
}

std::string directory_of(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  return parent.string();
}

}  // namespace

std::string upper(std::string_view s) {
  std::string r(s);
  for (char& c : r)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return r;
}

bool looks_numeric(std::string_view s) {
  if (s.empty()) return false;
  const char c = s[0];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

bool parse_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  if (s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  // Fortran-style exponents (1.0D3) appear in decks written by older tools.
  char buf[64];
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (s.size() < sizeof buf && (std::memchr(s.data(), 'D', s.size()) ||
                                std::memchr(s.data(), 'd', s.size()))) {
    for (std::size_t i = 0; i < s.size(); ++i)
      buf[i] = (s[i] == 'D' || s[i] == 'd') ? 'E' : s[i];
    first = buf;
    last = buf + s.size();
  }
  const auto r = std::from_chars(first, last, out);
  return r.ec == std::errc() && r.ptr == last;
}

bool parse_int(std::string_view s, std::int64_t& out) {
  if (s.empty()) return false;
  if (s[0] == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

void split_fields(const Line& line, std::vector<Field>& out, bool& ended_with_comma) {
  out.clear();
  const std::string_view s = line.text;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = s.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? s.size() : comma;
    std::size_t lead = 0;
    const std::string_view f = trim(s.substr(start, end - start), lead);
    out.push_back({f, static_cast<std::uint32_t>(start + lead + 1)});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  // "1, 2," : the empty field after the final comma is not a value but a continuation mark.
  ended_with_comma = out.size() > 1 && out.back().text.empty();
  if (ended_with_comma) out.pop_back();
}

const Param* KeywordLine::find(std::string_view upper_name) const {
  for (const auto& p : params)
    if (p.name == upper_name) return &p;
  return nullptr;
}

KeywordLine parse_keyword_line(const Line& line) {
  KeywordLine k;
  k.line = line;
  std::vector<Field> parts;
  bool trailing = false;
  split_fields(line, parts, trailing);
  // Keyword name: after the '*', words upper-cased and joined by single blanks.
  std::string_view name = parts.empty() ? std::string_view{} : parts[0].text;
  if (!name.empty() && name[0] == '*') name.remove_prefix(1);
  bool gap = false;
  for (char c : name) {
    if (is_blank(c)) {
      gap = !k.name.empty();
      continue;
    }
    if (gap) k.name += ' ';
    gap = false;
    k.name += (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
  }
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const Field& f = parts[i];
    if (f.text.empty()) continue;
    Param p;
    p.column = f.column;
    const std::size_t eq = f.text.find('=');
    std::size_t lead = 0;
    if (eq == std::string_view::npos) {
      p.name = upper(f.text);
    } else {
      std::size_t lead_name = 0;
      p.name = upper(trim(f.text.substr(0, eq), lead_name));
      std::string_view v = trim(f.text.substr(eq + 1), lead);
      p.value_column = static_cast<std::uint32_t>(f.column + eq + 1 + lead);
      // Abaqus names may be quoted ("Set 1"): the quotes are not part of the name.
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
      p.value = std::string(v);
      p.has_value = true;
    }
    // Abaqus allows blanks inside parameter names ("ELSET = x"): normalise them away.
    std::string compact;
    for (char c : p.name)
      if (!is_blank(c)) compact += c;
    p.name = compact;
    k.params.push_back(std::move(p));
  }
  return k;
}

void LineStream::push_text(std::string text, const std::string& virtual_path) {
  const std::string dir = virtual_path == "<string>" ? std::string() : directory_of(virtual_path);
  SourceText& src = files_.emplace_back();
  src.path = virtual_path;
  src.directory = dir;
  src.owned = std::move(text);
  src.text = src.owned;
  frames_.push_back({&src, 0, 0});
}

std::vector<std::string> LineStream::file_paths() const {
  std::vector<std::string> paths;
  for (const auto& f : files_)
    if (f.on_disk) paths.push_back(f.path);
  return paths;
}

void LineStream::push_file(const std::string& path, const SourceLocation& included_from,
                           const std::string& as_written) {
  // Regular files only, size-capped (a FIFO would block the open, /dev/zero never ends).
  const std::string problem = input_file_problem(path, limits::deck_file_bytes, "model deck");
  std::ifstream in;
  if (problem.empty()) in.open(path, std::ios::binary);
  if (!problem.empty() || !in) {
    const std::string why = !problem.empty() ? problem : std::strerror(errno);
    if (included_from.file.empty())
      throw SourceError(SourceLocation{path, 0, 0}, "cannot open the model file: " + why);
    const bool relative = std::filesystem::path(as_written).is_relative();
    diag_.error(included_from, "cannot open included file '" + as_written + "'" +
                                   (relative ? " (relative to this file)" : "") + ": " + why);
    return;
  }
  if (frames_.size() >= max_include_depth) {
    diag_.error(included_from, "*INCLUDE nested deeper than " +
                                   std::to_string(max_include_depth) +
                                   " levels (does a file include itself?)");
    return;
  }
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  in.seekg(0, std::ios::beg);
  SourceText& src = files_.emplace_back();
  src.path = path;
  src.on_disk = true;
  src.directory = directory_of(path);
  if (size > 0) {
    const auto n = static_cast<std::size_t>(size);
    src.buffer.reset(new char[n]);
    advise_huge_pages(src.buffer.get(), n);
    in.read(src.buffer.get(), size);
    if (in.gcount() != size) {
      diag_.error(included_from.file.empty() ? SourceLocation{path, 0, 0} : included_from,
                  "cannot read '" + path + "'");
      files_.pop_back();
      return;
    }
    src.text = std::string_view(src.buffer.get(), n);
  }
  frames_.push_back({&src, 0, 0});
}

bool LineStream::raw_next(Line& out) {
  while (!frames_.empty()) {
    auto& f = frames_.back();
    const std::string_view text = f.file->text;
    while (f.offset < text.size()) {
      const char* begin = text.data() + f.offset;
      const std::size_t left = text.size() - f.offset;
      const void* nl = std::memchr(begin, '\n', left);
      const std::size_t len = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin)
                                 : left;
      f.offset += len + (nl ? 1 : 0);
      ++f.line;
      std::string_view s(begin, len);
      if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
      std::size_t i = 0;
      while (i < s.size() && is_blank(s[i])) ++i;
      if (i == s.size()) continue;                                  // blank line
      if (s[i] == '*' && i + 1 < s.size() && s[i + 1] == '*') continue;  // comment
      out.text = s;
      out.file = f.file;
      out.number = f.line;
      out.offset = static_cast<std::size_t>(begin - text.data());
      out.is_keyword = s[i] == '*';
      return true;
    }
    frames_.pop_back();
  }
  return false;
}

void LineStream::handle_include(const Line& line) {
  const KeywordLine k = parse_keyword_line(line);
  const Param* input = k.find("INPUT");
  if (!input || input->value.empty()) {
    diag_.error(line.at(1), "*INCLUDE needs INPUT=<file name>");
    return;
  }
  std::string path = input->value;
  if (path.size() >= 2 && (path.front() == '"' || path.front() == '\'') &&
      path.back() == path.front())
    path = path.substr(1, path.size() - 2);
  const std::string as_written = path;
  const std::filesystem::path p(path);
  if (p.is_relative() && !line.file->directory.empty())
    path = (std::filesystem::path(line.file->directory) / p).string();
  push_file(path, line.at(input->value_column), as_written);
}

bool LineStream::next(Line& out) {
  if (has_pending_) {
    has_pending_ = false;
    out = pending_;
    return true;
  }
  while (raw_next(out)) {
    // A keyword line ending with a comma continues on the next line (Abaqus rule); columns of
    // diagnostics then count along the joined text.
    if (out.is_keyword) {
      std::size_t end = out.text.size();
      while (end > 0 && is_blank(out.text[end - 1])) --end;
      if (end > 0 && out.text[end - 1] == ',') {
        std::string joined(out.text);
        Line more;
        const Line first = out;
        while (!joined.empty() && joined.back() != ',') joined.pop_back();
        while (true) {
          const std::vector<Position::Frame> before = frames_;
          if (!raw_next(more)) break;
          if (more.is_keyword || more.file != first.file) {
            frames_ = before;  // not a continuation after all: read it again next time
            break;
          }
          joined += std::string(more.text);
          std::size_t e = more.text.size();
          while (e > 0 && is_blank(more.text[e - 1])) --e;
          if (e == 0 || more.text[e - 1] != ',') break;
          while (!joined.empty() && joined.back() != ',') joined.pop_back();
        }
        joined_.push_back(std::move(joined));
        out = first;
        out.text = joined_.back();
      }
    }
    if (out.is_keyword) {
      // Cheap test before the full keyword parse: only *INCLUDE is expanded here.
      std::string_view s = out.text;
      while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
      if (s.size() >= 8 && upper(s.substr(0, 8)) == "*INCLUDE") {
        handle_include(out);
        continue;
      }
    }
    return true;
  }
  return false;
}

std::size_t LineStream::data_lines_ahead() const {
  if (frames_.empty()) return 0;
  const auto& f = frames_.back();
  const std::string_view text = f.file->text;
  std::size_t pos = has_pending_ ? pending_.offset : f.offset;
  std::size_t count = 0;
  while (pos < text.size()) {
    std::size_t i = pos;
    while (i < text.size() && is_blank(text[i])) ++i;
    if (i + 1 < text.size() && text[i] == '*' && text[i + 1] != '*') break;
    const void* nl = std::memchr(text.data() + pos, '\n', text.size() - pos);
    ++count;
    if (!nl) break;
    pos = static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) + 1;
  }
  return count;
}

void LineStream::unread(const Line& line) {
  pending_ = line;
  has_pending_ = true;
}

LineStream::Position LineStream::position() const {
  Position p{frames_};
  if (has_pending_) {
    // Step back over the pending line so a later seek re-reads it. Its file may have been
    // left already (a keyword line ending in ',' at the end of the input looks ahead for its
    // continuation and pops the last frame): then a frame of its own re-reads it from there.
    if (!p.frames.empty() && p.frames.back().file == pending_.file) {
      auto& top = p.frames.back();
      top.offset = pending_.offset;
      top.line = pending_.number - 1;
    } else {
      p.frames.push_back({pending_.file, pending_.offset, pending_.number - 1});
    }
  }
  return p;
}

void LineStream::seek(const Position& p) {
  frames_ = p.frames;
  has_pending_ = false;
}

}  // namespace wvbi::meshio::inp
