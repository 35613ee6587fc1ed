/* xml_check.h - a small XML well-formedness checker for the SVG pictures the CLI writes, so the
 * tests need no xmllint: one root element, properly nested and closed tags, quoted attribute
 * values without '<', no attribute twice in a tag, only the five predefined entities and
 * numeric character references, no stray text outside the root, comments and an optional
 * <?xml ...?> declaration at the start. DOCTYPE and CDATA are rejected (our files have none). */
#ifndef CF_XML_CHECK_H
#define CF_XML_CHECK_H

#include <stddef.h>

/* 0 if doc is well-formed; else -1 and a message with the line number in err. */
int xml_well_formed(const char *doc, char *err, size_t errlen);

/* Elements <TAG ... class="CLS" ...> in doc (TAG NULL: any tag). Counts only; assumes doc is
 * well-formed. */
int xml_count(const char *doc, const char *tag, const char *cls);

#endif
