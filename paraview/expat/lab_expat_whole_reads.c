/* Makes every expat parser of the process parse what it is given at once, as expat did before
 * 2.6.0 and bookworm's 2.5.0-1+deb12u2 (which took 2.6.0's reparse deferral, CVE-2023-52425).
 * VTK's XML readers before 9.3.1, ParaView 5.11's among them, feed a file in pieces and stop
 * at its appended data; with the deferral they fail on it ("not well-formed (invalid token)"),
 * and on inline data too in a parallel read. scripts/pvbatch preloads this library
 * (LD_PRELOAD): each parser VTK makes is made by expat's own call and then has the deferral
 * turned off. Where expat has no deferral (XML_SetReparseDeferralEnabled missing), it does
 * nothing. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <expat.h>

typedef XML_Bool (*SetDeferral)(XML_Parser, XML_Bool);

static XML_Parser whole_reads(XML_Parser parser)
{
  SetDeferral set = (SetDeferral)dlsym(RTLD_NEXT, "XML_SetReparseDeferralEnabled");
  if (parser && set)
  {
    set(parser, XML_FALSE);
  }
  return parser;
}

XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  XML_Parser (*create)(const XML_Char*) = (XML_Parser(*)(const XML_Char*))dlsym(RTLD_NEXT, "XML_ParserCreate");
  return whole_reads(create(encoding));
}

XML_Parser XML_ParserCreateNS(const XML_Char* encoding, XML_Char separator)
{
  XML_Parser (*create)(const XML_Char*, XML_Char) =
    (XML_Parser(*)(const XML_Char*, XML_Char))dlsym(RTLD_NEXT, "XML_ParserCreateNS");
  return whole_reads(create(encoding, separator));
}

XML_Parser XML_ParserCreate_MM(
  const XML_Char* encoding, const XML_Memory_Handling_Suite* memory, const XML_Char* separator)
{
  XML_Parser (*create)(const XML_Char*, const XML_Memory_Handling_Suite*, const XML_Char*) =
    (XML_Parser(*)(const XML_Char*, const XML_Memory_Handling_Suite*, const XML_Char*))dlsym(
      RTLD_NEXT, "XML_ParserCreate_MM");
  return whole_reads(create(encoding, memory, separator));
}
