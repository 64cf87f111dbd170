#include "record/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "core/checksum.h"
#include "core/error.h"
#include "fsys/atomic_file.h"
#include "fsys/dir.h"
#include "record/frame_json.h"

namespace fcd {

using nlohmann::json;

namespace {

std::string line(const json& j) {
  const std::string text = j.dump();
  return text + " " + checksumHex(text) + "\n";
}

// The lines of |text| whose checksums hold, up to the first that does not (a torn tail);
// |consumed| is where they end.
std::vector<json> validLines(const std::string& text, size_t* consumed = nullptr) {
  std::vector<json> out;
  size_t pos = 0;
  if (consumed) *consumed = 0;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;
    const std::string l = text.substr(pos, end - pos);
    pos = end + 1;
    const size_t space = l.rfind(' ');
    if (space == std::string::npos || checksumHex(l.substr(0, space)) != l.substr(space + 1)) break;
    try {
      out.push_back(json::parse(l.substr(0, space)));
    } catch (const json::exception&) {
      break;
    }
    if (consumed) *consumed = pos;
  }
  return out;
}

std::string randomEpoch() {
  std::random_device rd;
  const std::uint64_t v = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return checksumHex(std::string(reinterpret_cast<const char*>(&v), sizeof v));
}

json recordJson(const JournalRecord& r) {
  const ManifestEntry& e = r.entry;
  switch (r.kind) {
    case JournalRecord::Kind::Frame: {
      json j = {{"frame", frameJson(e.frame)},
                {"file", e.file},
                {"bytes", e.bytes},
                {"checksum", e.checksum}};
      if (e.offset) j["offset"] = *e.offset;
      return j;
    }
    case JournalRecord::Kind::Drop:
      return {{"drop", frameJson(e.frame)}};
    case JournalRecord::Kind::Complete:
      return {{"complete", {{"file", e.file}, {"bytes", e.bytes}, {"checksum", e.checksum}}}};
    case JournalRecord::Kind::Incomplete:
      break;
  }
  return {{"incomplete", true}};
}

// Applies the records after the header to |m|.
void apply(const std::vector<json>& lines, Manifest& m) {
  std::map<long long, ManifestEntry> frames;  // by thousandths of a frame
  for (ManifestEntry& e : m.frames) frames[frameMillis(e.frame)] = std::move(e);
  for (size_t i = 1; i < lines.size(); ++i) {
    const json& j = lines[i];
    try {
      if (j.contains("drop")) {
        frames.erase(frameMillis(frameFromJson(j.at("drop"))));
      } else if (j.contains("complete")) {
        const json& c = j.at("complete");
        m.complete = ManifestEntry{0,
                                   c.at("file").get<std::string>(),
                                   c.at("bytes").get<std::uint64_t>(),
                                   c.at("checksum").get<std::string>(),
                                   {}};
      } else if (j.contains("incomplete")) {
        m.complete.reset();
      } else {
        ManifestEntry e{frameFromJson(j.at("frame")),
                        j.at("file").get<std::string>(),
                        j.at("bytes").get<std::uint64_t>(),
                        j.at("checksum").get<std::string>(),
                        {}};
        if (j.contains("offset")) e.offset = j.at("offset").get<std::uint64_t>();
        frames[frameMillis(e.frame)] = std::move(e);
      }
    } catch (const json::exception&) {
      break;  // checksummed but not ours: stop, as at a torn line
    }
  }
  m.frames.clear();
  for (auto& [f, e] : frames) m.frames.push_back(std::move(e));
}

// The manifest |manifest_text| (may be empty: none) with the journal |journal_text| applied
// when it continues exactly those bytes.
Manifest combine(const std::optional<std::string>& manifest_text,
                 const std::optional<std::string>& journal_text, const std::string& label) {
  Manifest m;
  if (manifest_text) m = parseManifest(*manifest_text, label);
  if (!manifest_text || !journal_text) return m;
  const std::vector<json> lines = validLines(*journal_text);
  if (lines.empty() || lines[0].value("base", "") != checksumHex(*manifest_text)) return m;
  apply(lines, m);
  return m;
}

}  // namespace

std::string journalNameFor(const std::string& manifest_name) {
  std::string stem = manifest_name;
  const std::string suffix = ".manifest.json";
  if (stem.size() > suffix.size() &&
      stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0)
    stem.resize(stem.size() - suffix.size());
  return "." + stem + ".journal";
}

Journal::Journal(const Dir& dir, std::string manifest_name, Manifest identity)
    : dir_(dir),
      manifest_(std::move(manifest_name)),
      journal_(journalNameFor(manifest_)),
      identity_(std::move(identity)) {
  identity_.frames.clear();
  identity_.complete.reset();
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

Manifest Journal::load() const {
  return combine(dir_.read(manifest_, 1ull << 30), dir_.read(journal_, 1ull << 30),
                 dir_.pathOf(manifest_));
}

Manifest Journal::open(bool replace, bool& fresh) {
  fresh = false;
  Manifest state;
  try {
    state = load();
  } catch (const Error&) {
    if (!replace)
      fail(ErrorKind::CannotCreate, dir_.pathOf(manifest_),
           "is not a valid manifest, so the outputs beside it cannot be trusted (use "
           "--overwrite to replace them)");
    fresh = true;
    return identity_;
  }
  if (state.tool_version.empty()) {
    fresh = true;
    return identity_;
  }
  if (!state.sameJob(identity_)) {
    if (!replace)
      fail(ErrorKind::CannotCreate, dir_.pathOf(manifest_),
           "the folder holds another job's output: " + state.differenceFrom(identity_) +
               " (use --overwrite to replace it, or another folder)");
    fresh = true;
    return identity_;
  }
  return state;
}

void Journal::recordJob() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  writeFileDurably(dir_, manifest_, manifestToJson(identity_));
  dir_.remove(journal_);
  dir_.sync();
}

void Journal::createJournal(const std::string& base) {
  header_ = line({{"fcdeform_journal", 1}, {"base", base}, {"epoch", randomEpoch()}});
  writeFileDurably(dir_, journal_, header_);
  fd_ = ::openat(dir_.fd(), journal_.c_str(), O_RDWR | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0) fail(ErrorKind::IoError, dir_.pathOf(journal_), std::strerror(errno));
}

void Journal::ensureCurrent() {
  // Ours still when the name holds the file we have open and it starts with our header (the
  // inode alone could be reused by a file made after a compaction).
  const auto st = dir_.stat(journal_);
  if (fd_ >= 0 && st && st->st_ino == ino_) {
    std::string head(header_.size(), '\0');
    if (::pread(fd_, head.data(), head.size(), 0) == static_cast<ssize_t>(head.size()) &&
        head == header_) {
      char last = '\n';
      if (st->st_size > 0 && ::pread(fd_, &last, 1, st->st_size - 1) == 1 && last == '\n') return;
    }
  }
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  const std::optional<std::string> manifest_text = dir_.read(manifest_, 1ull << 30);
  const Manifest state =
      manifest_text ? parseManifest(*manifest_text, dir_.pathOf(manifest_)) : Manifest{};
  if (!state.sameJob(identity_))
    fail(ErrorKind::CannotCreate, dir_.pathOf(manifest_),
         "another job took the folder over while this run wrote (" +
             (state.tool_version.empty() ? std::string("its manifest was removed")
                                         : state.differenceFrom(identity_)) +
             ")");
  const std::string base = checksumHex(*manifest_text);
  const std::optional<std::string> text = dir_.read(journal_, 1ull << 30);
  size_t good = 0;
  const std::vector<json> lines = text ? validLines(*text, &good) : std::vector<json>{};
  if (lines.empty() || lines[0].value("base", "") != base) {
    createJournal(base);
  } else {
    fd_ = ::openat(dir_.fd(), journal_.c_str(), O_RDWR | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
    if (fd_ < 0) fail(ErrorKind::IoError, dir_.pathOf(journal_), std::strerror(errno));
    header_ = text->substr(0, text->find('\n') + 1);
    // Cut a torn tail, so that the next line starts on a line of its own.
    if (good < text->size() && ::ftruncate(fd_, static_cast<off_t>(good)) != 0)
      fail(ErrorKind::IoError, dir_.pathOf(journal_), std::strerror(errno));
  }
  struct stat own {};
  ::fstat(fd_, &own);
  ino_ = own.st_ino;
}

void Journal::append(const std::vector<JournalRecord>& records) {
  if (records.empty()) return;
  ensureCurrent();
  std::string text;
  for (const JournalRecord& r : records) text += line(recordJson(r));
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      fail(ErrorKind::IoError, dir_.pathOf(journal_),
           std::string("write failed: ") + std::strerror(n < 0 ? errno : ENOSPC));
    done += static_cast<size_t>(n);
  }
  // No fdatasync: a claim only needs to outlive the process (a kill), which write() gives; a
  // power loss can take a claim with the frame bytes it was about, which are not synced one
  // by one either, and --resume checks every claim against the bytes.
}

void Journal::compact() {
  const Manifest state = load();
  if (state.tool_version.empty() || !state.sameJob(identity_)) return;  // not ours to fold
  writeFileDurably(dir_, manifest_, manifestToJson(state));
  dir_.remove(journal_);
  dir_.sync();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void Journal::compactOrForget() {
  const Manifest state = load();
  if (state.tool_version.empty() || !state.sameJob(identity_)) return;
  if (!state.frames.empty() || state.complete) return compact();
  dir_.remove(manifest_);
  dir_.remove(journal_);
  dir_.sync();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Manifest readJobRecord(const std::string& manifest_path) {
  const std::filesystem::path p(manifest_path);
  const Dir dir(p.parent_path().empty() ? "." : p.parent_path().string(), Dir::Access::Read);
  const std::string name = p.filename().string();
  const std::optional<std::string> text = dir.read(name, 1ull << 30);
  if (!text) fail(ErrorKind::InputMissing, manifest_path, "no such manifest");
  return combine(text, dir.read(journalNameFor(name), 1ull << 30), manifest_path);
}

}  // namespace fcd
