#pragma once
// The browser console's files (app/console/), built into the binary so that `walksim serve`
// needs nothing beside it: no CDN, no network, no install folder.
#include <map>
#include <string>

#include "app/web_server.h"

namespace walksim {

// By request path: "/" (index.html), "/console.js", "/console.css".
std::map<std::string, web::StaticFile> consoleFiles();

}  // namespace walksim
