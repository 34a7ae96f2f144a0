/* SPDX-License-Identifier: BSD-3-Clause */
/* Loaded with LD_PRELOAD by the MPI test of RedistributeDataSet. Debian 12's
 * expat (2.5.0-1+deb12u5) defers reparsing of long tokens (its fix of
 * CVE-2023-52425), and ParaView 5.11's XML readers, which feed a file in
 * pieces and stop at its appended data, then fail with "not well-formed
 * (invalid token)". RedistributeDataSet sends its pieces between ranks as
 * such XML, so it fails on every rank. Every parser made here has deferral
 * off, as VTK itself does since 9.3; nothing else changes. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <expat.h>

typedef XML_Parser (*CreateParser)(const XML_Char*);
typedef XML_Parser (*CreateParserNS)(const XML_Char*, XML_Char);

static XML_Parser WithoutDeferral(XML_Parser parser)
{
  if (parser)
  {
    XML_SetReparseDeferralEnabled(parser, XML_FALSE);
  }
  return parser;
}

XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  CreateParser next = (CreateParser)dlsym(RTLD_NEXT, "XML_ParserCreate");
  return WithoutDeferral(next(encoding));
}

XML_Parser XML_ParserCreateNS(const XML_Char* encoding, XML_Char separator)
{
  CreateParserNS next = (CreateParserNS)dlsym(RTLD_NEXT, "XML_ParserCreateNS");
  return WithoutDeferral(next(encoding, separator));
}
