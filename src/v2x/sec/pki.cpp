#include "coopdrive/v2x/sec/pki.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/secured.hpp"

namespace coopdrive {
namespace v2x {
namespace sec {

namespace {

void writeCert(const std::string& path, const Certificate& c) {
  const std::vector<std::uint8_t> b = oer::encode(c);
  std::ofstream f(path, std::ios::binary);
  if (!f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size())) || !(f.flush()))
    throw std::runtime_error("[sec] cannot write " + path);
}

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

void removeTree(const std::string& dir) {
  // Only what makePki writes: the folder's files, then the folder.
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") std::remove((dir + "/" + n).c_str());
    }
    ::closedir(d);
  }
  ::rmdir(dir.c_str());
}

/// Station `st`'s ticket issued by the AA (an RSU's permissions or an AV's), valid `hours` from
/// an hour before simulation time 0: its key, then its certificate, each written beside and
/// renamed into place (a reader sees a ticket whole or not at all).
void writeTicket(const std::string& dir, const PkiStation& st, const PkiSpec& spec, const Certificate& aa,
                 const EcKey& aa_key) {
  const std::int64_t start = time32(0.0, spec.utc_second_of_hour_at_zero) - 3600;
  const std::vector<std::int64_t> app = st.rsu ? std::vector<std::int64_t>{psid::kSpatem, psid::kMapem, psid::kMavenLam}
                                               : std::vector<std::int64_t>{psid::kCam, psid::kMaven};
  const EcKey k = EcKey::generate();
  const std::string key = dir + "/" + st.name + ".key.pem", cert = dir + "/" + st.name + ".cert";
  k.writePem(key + ".tmp");
  writeCert(cert + ".tmp", issue({st.name, start, spec.hours, app, {}, false}, k.publicKey(), &aa, aa_key));
  if (std::rename((key + ".tmp").c_str(), key.c_str()) != 0 || std::rename((cert + ".tmp").c_str(), cert.c_str()) != 0)
    throw std::runtime_error("[sec] cannot write the ticket of '" + st.name + "' in " + dir);
}

}  // namespace

void makePki(const std::string& dir, const PkiSpec& spec) {
  if (spec.stations.empty()) throw std::invalid_argument("[sec::makePki] no stations");
  if (spec.hours < 1 || spec.hours > 65535) throw std::invalid_argument("[sec::makePki] hours must be 1..65535");
  for (const PkiStation& st : spec.stations)
    if (const std::string& s = st.name; s.empty() || s == "root" || s == "aa" || s.find('/') != std::string::npos || s.size() > 200)
      throw std::invalid_argument("[sec::makePki] a station may not be named '" + s + "'");
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST)
    throw std::runtime_error("[sec::makePki] cannot create " + dir + ": " + std::strerror(errno));
  if (exists(dir + "/root.cert") || exists(dir + "/trust.txt"))
    throw std::invalid_argument("[sec::makePki] " + dir + " already holds a PKI");
  const std::int64_t start = time32(0.0, spec.utc_second_of_hour_at_zero) - 3600;
  const EcKey root_key = EcKey::generate(), aa_key = EcKey::generate();
  const Certificate root = issue({"root.coopdrive", start, spec.hours, {}, {}, true}, root_key.publicKey(), nullptr, root_key);
  const std::vector<std::int64_t> all = {psid::kCam, psid::kSpatem, psid::kMapem, psid::kMaven, psid::kMavenLam};
  const Certificate aa = issue({"aa.coopdrive", start, spec.hours, {}, all, false}, aa_key.publicKey(), &root, root_key);
  writeCert(dir + "/root.cert", root);
  root_key.writePem(dir + "/root.key.pem");
  writeCert(dir + "/aa.cert", aa);
  aa_key.writePem(dir + "/aa.key.pem");
  for (const PkiStation& st : spec.stations) writeTicket(dir, st, spec, aa, aa_key);
  // Last: trust.txt marks a complete PKI (ensurePki uses a folder that has it).
  const std::string tmp = dir + "/trust.txt.tmp";
  {
    std::ofstream t(tmp);
    t << "# the run's trust store (coopdrive_pki): roots, then authorities\nroot root.cert\nauthority aa.cert\n";
    if (!t.flush()) throw std::runtime_error("[sec::makePki] cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), (dir + "/trust.txt").c_str()) != 0)
    throw std::runtime_error("[sec::makePki] cannot write " + dir + "/trust.txt");
}

namespace {
/// `dir` without trailing slashes ("/" stays "/").
std::string trimmed(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}
}  // namespace

bool ensurePki(const std::string& dir_in, const PkiSpec& spec) {
  const std::string dir = trimmed(dir_in);
  if (dir.empty()) throw std::invalid_argument("[sec::ensurePki] an empty folder name");
  // Its parent may not exist yet (a node that starts before the one that makes the run's folder).
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(dir).parent_path(), ec);
  bool made = false;
  if (!exists(dir + "/trust.txt")) {
    char tmpl[4096];
    const std::string t = dir + ".tmp.XXXXXX";
    if (t.size() >= sizeof tmpl) throw std::invalid_argument("[sec::ensurePki] path too long: " + dir);
    std::strcpy(tmpl, t.c_str());
    if (::mkdtemp(tmpl) == nullptr)
      throw std::runtime_error("[sec::ensurePki] cannot create a folder beside " + dir + ": " + std::strerror(errno));
    const std::string tmp = tmpl;
    try {
      makePki(tmp, spec);
    } catch (...) {
      removeTree(tmp);
      throw;
    }
    // rename() over an empty folder succeeds, over a PKI another process made fails: then theirs.
    if (std::rename(tmp.c_str(), dir.c_str()) == 0) {
      made = true;
    } else {
      removeTree(tmp);
      if (!exists(dir + "/trust.txt"))
        throw std::runtime_error("[sec::ensurePki] cannot put the PKI at " + dir + ": " + std::strerror(errno));
    }
  }
  // A PKI made for another scenario (the default folder of runs started by hand): the missing
  // tickets issued by its AA, one process at a time (flock on the folder's .lock).
  std::vector<PkiStation> missing;
  for (const PkiStation& st : spec.stations)
    if (!exists(dir + "/" + st.name + ".cert") || !exists(dir + "/" + st.name + ".key.pem")) missing.push_back(st);
  if (missing.empty()) return made;
  const std::string lock = dir + "/.lock";
  const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0600);
  if (fd < 0 || ::flock(fd, LOCK_EX) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("[sec::ensurePki] cannot lock " + lock + ": " + std::strerror(errno));
  }
  try {
    for (const PkiStation& st : missing)
      if (!exists(dir + "/" + st.name + ".cert") || !exists(dir + "/" + st.name + ".key.pem")) {
        if (!exists(dir + "/aa.key.pem"))
          throw std::invalid_argument("[sec::ensurePki] the PKI in " + dir + " has no ticket for '" + st.name +
                                      "' and no AA key to issue one (remove the folder)");
        writeTicket(dir, st, spec, readCertificate(dir + "/aa.cert"), EcKey::readPem(dir + "/aa.key.pem"));
      }
  } catch (...) {
    ::close(fd);  // releases the lock
    throw;
  }
  ::close(fd);
  return made;
}

}  // namespace sec
}  // namespace v2x
}  // namespace coopdrive
