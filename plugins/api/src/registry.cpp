#include "polyp/plugin/registry.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QPluginLoader>
#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "polyp/anim/message.h"

Q_IMPORT_PLUGIN(GltfPlugin)
Q_IMPORT_PLUGIN(MeshFilesPlugin)
Q_IMPORT_PLUGIN(AssimpPlugin)

namespace polyp::plugin {

using anim::Error;
using anim::message;

namespace {

struct Capability {
  const char* iid;
  const char* name;
};
constexpr Capability kCapabilities[] = {{POLYP_EXPORTER_IID, "exporter"},
                                        {POLYP_IMPORTER_IID, "importer"},
                                        {POLYP_SECONDARY_MODEL_IID, "secondary-model"},
                                        {POLYP_GROUP_TOOL_IID, "group-tool"}};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// Checks a plugin's metadata ({"IID": …, "MetaData": manifest}); fills `info`, returns the reason
/// to refuse it (empty when it is fine).
std::string check(const QJsonObject& meta, PluginInfo& info) {
  info.iid = meta.value("IID").toString().toStdString();
  const QJsonObject manifest = meta.value("MetaData").toObject();
  info.name = manifest.value("name").toString().toStdString();
  info.description = manifest.value("description").toString().toStdString();
  for (const auto& c : manifest.value("capabilities").toArray())
    info.capabilities.push_back(c.toString().toStdString());
  const auto slash = info.iid.rfind('/');
  const std::string family = info.iid.substr(0, slash);
  bool known = false, sameVersion = false;
  for (const auto& c : kCapabilities) {
    const std::string iid = c.iid;
    if (iid.substr(0, iid.rfind('/')) == family) known = true;
    if (iid == info.iid) sameVersion = true;
  }
  if (!known) return message("'", info.iid, "' is not a Polyp plugin interface");
  const int api = manifest.value("api").toInt(-1);
  if (!sameVersion || api != kApiVersion) {
    const std::string built = api >= 0 ? std::to_string(api) : info.iid.substr(slash + 1);
    return message("built for Polyp plugin API ", built, "; this Polyp speaks API ", kApiVersion,
                   ": rebuild the plugin against this Polyp's plugins/api headers");
  }
  if (info.name.empty()) return "its manifest has no \"name\"";
  return {};
}

}  // namespace

Registry::Registry() {
  const auto statics = QPluginLoader::staticPlugins();
  for (const auto& p : statics) {
    PluginInfo info;
    info.file = "built-in";
    info.error = check(p.metaData(), info);
    // Only a built-in plugin may read in this process; a plugin from a folder saying so is not.
    info.inProcess = p.metaData().value("MetaData").toObject().value("in_process").toBool();
    if (!info.error.empty()) {
      infos_.push_back(std::move(info));
      continue;
    }
    add(p.instance(), std::move(info));
  }
}

Registry::~Registry() {
  // The libraries stay loaded for the life of the process (instances may be referenced anywhere).
  for (void* l : loaders_) delete static_cast<QPluginLoader*>(l);
}

Registry& Registry::instance() {
  static Registry* registry = [] {
    auto* r = new Registry;  // never destroyed: plugin code may run until exit
    for (const auto& folder : defaultFolders()) r->loadFolder(folder);
    return r;
  }();
  return *registry;
}

std::vector<std::filesystem::path> Registry::defaultFolders() {
  std::vector<std::filesystem::path> out;
  if (const char* env = std::getenv("POLYP_PLUGIN_PATH")) {
    std::string s = env;
    for (std::size_t from = 0; from <= s.size();) {
      const std::size_t to = std::min(s.find(':', from), s.size());
      if (to > from) out.emplace_back(s.substr(from, to - from));
      from = to + 1;
    }
  }
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / "plugins");
  return out;
}

void Registry::loadFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) loadFile(f);
}

const PluginInfo& Registry::loadFile(const std::filesystem::path& file) {
  auto* loader = new QPluginLoader(QString::fromStdString(file.string()));
  PluginInfo info;
  info.file = file.string();
  const QJsonObject meta = loader->metaData();
  if (meta.isEmpty()) {
    info.error = "not a Qt plugin (no plugin metadata)";
  } else {
    info.error = check(meta, info);
  }
  if (info.error.empty()) {
    QObject* instance = loader->instance();
    if (!instance) {
      info.error = message("cannot load: ", loader->errorString().toStdString());
    } else {
      loaders_.push_back(loader);
      add(instance, std::move(info));
      return infos_.back();
    }
  }
  delete loader;
  infos_.push_back(std::move(info));
  return infos_.back();
}

void Registry::add(QObject* instance, PluginInfo info) {
  bool any = false;
  if (auto* e = qobject_cast<Exporter*>(instance)) exporters_.push_back(e), any = true;
  if (auto* i = qobject_cast<Importer*>(instance)) {
    importers_.push_back(i);
    if (info.inProcess) inProcess_.push_back(i);
    any = true;
  }
  if (auto* g = qobject_cast<GroupTool*>(instance)) groupTools_.push_back(g), any = true;
  if (auto* s = qobject_cast<SecondaryModelProvider*>(instance)) {
    secondary_.push_back(s);
    anim::registerSecondaryModel(s->model());  // projects can name it from now on
    any = true;
  }
  info.loaded = any;
  if (!any) info.error = "it implements none of the interfaces its IID names";
  infos_.push_back(std::move(info));
}

const Exporter* Registry::exporterFor(const std::filesystem::path& file) const {
  const std::string ext = lower(file.extension().string());
  for (const Exporter* e : exporters_) {
    const auto x = e->extensions();
    if (std::find(x.begin(), x.end(), ext) != x.end()) return e;
  }
  return nullptr;
}

const Importer* Registry::importerFor(const std::filesystem::path& file) const {
  const std::string ext = lower(file.extension().string());
  for (const Importer* i : importers_) {
    const auto x = i->extensions();
    if (std::find(x.begin(), x.end(), ext) != x.end()) return i;
  }
  return nullptr;
}

bool Registry::readsInProcess(const Importer* importer) const {
  return std::find(inProcess_.begin(), inProcess_.end(), importer) != inProcess_.end();
}

std::vector<std::shared_ptr<const anim::SecondaryMotionModel>> Registry::secondaryModels() const {
  std::vector<std::shared_ptr<const anim::SecondaryMotionModel>> out;
  for (const auto* s : secondary_) out.push_back(s->model());
  return out;
}

namespace {
template <class T>
std::string extensionList(const std::vector<const T*>& all) {
  std::string list;
  for (const T* p : all) {
    for (const auto& x : p->extensions()) list.append(list.empty() ? "" : ", ").append(x);
  }
  return list;
}
}  // namespace

const Exporter& exporterFor(const std::filesystem::path& path) {
  const Registry& r = Registry::instance();
  if (const Exporter* e = r.exporterFor(path)) return *e;
  throw Error(message("cannot export '", path.string(), "': no exporter for '", path.extension().string(),
                      "' (there are: ", extensionList(r.exporters()), ")"));
}

const Importer& importerFor(const std::filesystem::path& path) {
  const Registry& r = Registry::instance();
  if (const Importer* i = r.importerFor(path)) return *i;
  throw Error(message("cannot import '", path.string(), "': no importer for '", path.extension().string(),
                      "' (there are: ", extensionList(r.importers()), ")"));
}

}  // namespace polyp::plugin
