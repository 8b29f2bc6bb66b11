#include "LabGlewLookup.h"

#include <vtk_glew.h>

#include <dlfcn.h>
#include <link.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

namespace
{
using Proc = void (*)();
using Lookup = Proc (*)(const unsigned char*);
constexpr const char* lookupName = "glXGetProcAddressARB";

Lookup boundBefore = nullptr;

Proc osmesaFirst(const unsigned char* name)
{
  using CurrentContext = void* (*)();
  using GetProcAddress = Proc (*)(const char*);
  // Present only when libOSMesa is preloaded, which the OSMesa window requires.
  static const auto current = reinterpret_cast<CurrentContext>(dlsym(RTLD_DEFAULT, "OSMesaGetCurrentContext"));
  static const auto lookup = reinterpret_cast<GetProcAddress>(dlsym(RTLD_DEFAULT, "OSMesaGetProcAddress"));
  if (current && lookup && current())
  {
    // GLX's own functions, which GLEW's glxewInit asks for too, OSMesa does not have.
    if (Proc proc = lookup(reinterpret_cast<const char*>(name)))
    {
      return proc;
    }
  }
  return boundBefore ? boundBefore(name) : nullptr;
}

// The loaded object that holds an address, as the dynamic linker sees it.
struct LoadedObject
{
  std::uintptr_t inside = 0;
  ElfW(Addr) base = 0;
  const ElfW(Dyn)* dynamic = nullptr;
  std::uintptr_t relroBegin = 0, relroEnd = 0;
};

int findObject(dl_phdr_info* info, size_t, void* data)
{
  auto& object = *static_cast<LoadedObject*>(data);
  bool holds = false;
  for (ElfW(Half) i = 0; i < info->dlpi_phnum; ++i)
  {
    const ElfW(Phdr)& segment = info->dlpi_phdr[i];
    const std::uintptr_t begin = info->dlpi_addr + segment.p_vaddr;
    holds = holds || (segment.p_type == PT_LOAD && object.inside >= begin && object.inside < begin + segment.p_memsz);
  }
  if (!holds)
  {
    return 0;
  }
  object.base = info->dlpi_addr;
  for (ElfW(Half) i = 0; i < info->dlpi_phnum; ++i)
  {
    const ElfW(Phdr)& segment = info->dlpi_phdr[i];
    if (segment.p_type == PT_DYNAMIC)
    {
      object.dynamic = reinterpret_cast<const ElfW(Dyn)*>(info->dlpi_addr + segment.p_vaddr);
    }
    else if (segment.p_type == PT_GNU_RELRO)
    {
      object.relroBegin = info->dlpi_addr + segment.p_vaddr;
      object.relroEnd = object.relroBegin + segment.p_memsz;
    }
  }
  return 1;
}

// Writes our lookup into one relocation slot; a slot under RELRO is read-only once loaded.
void rewrite(const LoadedObject& object, ElfW(Addr) offset)
{
  const std::uintptr_t slot = object.base + offset;
  const bool relro = slot >= object.relroBegin && slot < object.relroEnd;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  void* start = reinterpret_cast<void*>(slot & ~(page - 1));
  if (relro && mprotect(start, page, PROT_READ | PROT_WRITE) != 0)
  {
    return;
  }
  *reinterpret_cast<Lookup*>(slot) = &osmesaFirst;
  if (relro)
  {
    mprotect(start, page, PROT_READ);
  }
}

// Rewrites every relocation of the object against the lookup (its PLT slot, or a GOT entry
// where GLEW takes the lookup's address); returns how many.
template <typename Relocation>
int rewriteRelocations(const LoadedObject& object, const Relocation* relocations, size_t bytes,
  const ElfW(Sym)* symbols, const char* names)
{
  int rewritten = 0;
  for (size_t i = 0; i < bytes / sizeof(Relocation); ++i)
  {
    // ELF64_R_SYM or ELF32_R_SYM: the symbol's index above the relocation's type.
    const auto symbol = relocations[i].r_info >> (sizeof(relocations[i].r_info) == 8 ? 32 : 8);
    if (symbol != 0 && std::strcmp(names + symbols[symbol].st_name, lookupName) == 0)
    {
      rewrite(object, relocations[i].r_offset);
      ++rewritten;
    }
  }
  return rewritten;
}

std::string route()
{
  Dl_info glew{};
  const auto glewInitAddress = reinterpret_cast<void*>(&glewInit);
  if (!dladdr(glewInitAddress, &glew) || !glew.dli_fname)
  {
    return "GLEW's library could not be found";
  }
  if (void* handle = dlopen(glew.dli_fname, RTLD_LAZY | RTLD_NOLOAD))
  {
    // What GLEW's own dependencies define: libGLX's, for contexts that are not OSMesa's.
    boundBefore = reinterpret_cast<Lookup>(dlsym(handle, lookupName));
    dlclose(handle);
  }
  LoadedObject object;
  object.inside = reinterpret_cast<std::uintptr_t>(glewInitAddress);
  if (!dl_iterate_phdr(findObject, &object) || !object.dynamic)
  {
    return std::string(glew.dli_fname) + " has no dynamic section";
  }
  // glibc relocates these addresses in place where the section is writable, not elsewhere.
  const auto at = [&](ElfW(Addr) address) { return address < object.base ? address + object.base : address; };
  const ElfW(Sym)* symbols = nullptr;
  const char* names = nullptr;
  ElfW(Addr) plt = 0, rela = 0, rel = 0;
  size_t pltBytes = 0, relaBytes = 0, relBytes = 0;
  ElfW(Sxword) pltType = DT_RELA;
  for (const ElfW(Dyn)* entry = object.dynamic; entry->d_tag != DT_NULL; ++entry)
  {
    switch (entry->d_tag)
    {
      case DT_SYMTAB: symbols = reinterpret_cast<const ElfW(Sym)*>(at(entry->d_un.d_ptr)); break;
      case DT_STRTAB: names = reinterpret_cast<const char*>(at(entry->d_un.d_ptr)); break;
      case DT_JMPREL: plt = at(entry->d_un.d_ptr); break;
      case DT_PLTRELSZ: pltBytes = entry->d_un.d_val; break;
      case DT_PLTREL: pltType = static_cast<ElfW(Sxword)>(entry->d_un.d_val); break;
      case DT_RELA: rela = at(entry->d_un.d_ptr); break;
      case DT_RELASZ: relaBytes = entry->d_un.d_val; break;
      case DT_REL: rel = at(entry->d_un.d_ptr); break;
      case DT_RELSZ: relBytes = entry->d_un.d_val; break;
      default: break;
    }
  }
  if (!symbols || !names)
  {
    return std::string(glew.dli_fname) + " has no symbol table";
  }
  // REL on armhf and i386, RELA elsewhere.
  const size_t pltRela = plt && pltType == DT_RELA ? pltBytes : 0, pltRel = plt && pltType == DT_REL ? pltBytes : 0;
  const int rewritten =
    rewriteRelocations(object, reinterpret_cast<const ElfW(Rela)*>(plt), pltRela, symbols, names) +
    rewriteRelocations(object, reinterpret_cast<const ElfW(Rel)*>(plt), pltRel, symbols, names) +
    rewriteRelocations(object, reinterpret_cast<const ElfW(Rela)*>(rela), rela ? relaBytes : 0, symbols, names) +
    rewriteRelocations(object, reinterpret_cast<const ElfW(Rel)*>(rel), rel ? relBytes : 0, symbols, names);
  return rewritten > 0 ? "" : std::string(glew.dli_fname) + " does not import " + lookupName;
}
}

bool lablight::routeGlewLookupsToOSMesa(std::string& why)
{
  static const std::string failure = route();
  why = failure;
  return failure.empty();
}
