# install.mk - installing clayfilm (GNU conventions: PREFIX, DESTDIR for staged installs).
#   make install [PREFIX=/usr/local] [DESTDIR=]   bin/clayfilm, lib/libclayfilm.a,
#       include/clayfilm.h, lib/pkgconfig/clayfilm.pc, share/man/man1/clayfilm.1
#   make uninstall [PREFIX=...] [DESTDIR=]        removes exactly those five files
#   make install-check   installs into a temporary DESTDIR, builds a small program against the
#       installed header and library through pkg-config, runs it and the installed CLI, reads
#       the man page with `man -l`, uninstalls and checks nothing is left behind
# The .pc file holds PREFIX (where the files will live), never DESTDIR (where they are staged).
.PHONY: install uninstall install-check
PREFIX ?= /usr/local
DESTDIR ?=
INSTALL ?= install
CF_VERSION = $(shell sed -n 's/^\#define CF_VERSION_STRING "\(.*\)"/\1/p' include/clayfilm.h)
INSTALLED = bin/clayfilm lib/libclayfilm.a include/clayfilm.h lib/pkgconfig/clayfilm.pc \
            share/man/man1/clayfilm.1

install: prereq $(B)/clayfilm $(B)/libclayfilm.a
	@mkdir -p $(B)
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(CF_VERSION)|' clayfilm.pc.in > $(B)/clayfilm.pc
	$(INSTALL) -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib/pkgconfig \
	    $(DESTDIR)$(PREFIX)/include $(DESTDIR)$(PREFIX)/share/man/man1
	$(INSTALL) -m 755 $(B)/clayfilm $(DESTDIR)$(PREFIX)/bin/clayfilm
	$(INSTALL) -m 644 $(B)/libclayfilm.a $(DESTDIR)$(PREFIX)/lib/libclayfilm.a
	$(INSTALL) -m 644 include/clayfilm.h $(DESTDIR)$(PREFIX)/include/clayfilm.h
	$(INSTALL) -m 644 $(B)/clayfilm.pc $(DESTDIR)$(PREFIX)/lib/pkgconfig/clayfilm.pc
	$(INSTALL) -m 644 man/clayfilm.1 $(DESTDIR)$(PREFIX)/share/man/man1/clayfilm.1

uninstall:
	rm -f $(addprefix $(DESTDIR)$(PREFIX)/,$(INSTALLED))

install-check: prereq $(B)/clayfilm $(B)/libclayfilm.a
	@command -v pkg-config >/dev/null 2>&1 || { echo "clayfilm: pkg-config not found: apt-get install pkg-config"; exit 1; }
	B=$(B) CC="$(CC)" MAKE="$(MAKE)" sh verify/install_check.sh
