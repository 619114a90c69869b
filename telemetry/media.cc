#include "telemetry/media.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <vector>

#include "telemetry/render/gl_context.h"

namespace telemetry {
namespace {

constexpr const char* kModule = "libwalksim_media.so";

// Beside the running binary first (a copied build), then where this build put it.
Media* load() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::vector<std::string> places;
  if (!ec) places.push_back((exe.parent_path() / kModule).string());
  places.push_back(WALKSIM_MEDIA_MODULE);
  for (const std::string& path : places) {
    if (!std::filesystem::exists(path)) continue;
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) throw RenderError(path + ": cannot load the video and window module: " + dlerror());
    const auto entry = reinterpret_cast<Media* (*)()>(dlsym(lib, "walksim_media"));
    if (!entry) throw RenderError(path + ": not walksim's video and window module (no walksim_media)");
    return entry();
  }
  throw RenderError(std::string("the video and window module ") + kModule + " is in neither " + places.front() +
                    (places.size() > 1 ? " nor " + places.back() : std::string()) + ": rebuild walksim");
}

}  // namespace

Media& media() {
  static std::once_flag once;
  static Media* m = nullptr;
  std::call_once(once, [] { m = load(); });
  return *m;
}

}  // namespace telemetry
