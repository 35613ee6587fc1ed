/* exit_codes.h - the exit codes of build/clayfilm (documented in its --help), shared with the
 * CLI tests so the documentation, the program and the tests cannot drift apart. */
#ifndef CF_EXIT_CODES_H
#define CF_EXIT_CODES_H

enum {
    EXIT_CF_OK = 0,        /* the run ended normally; outputs written */
    EXIT_CF_USAGE = 1,     /* bad command line: unknown option, missing argument, --set without = */
    EXIT_CF_INPUT = 2,     /* bad input: scene unreadable, bad key/value/range, workspace too small
                              or not allocatable */
    EXIT_CF_NUMERIC = 3,   /* numerical failure: NaN, divergence, update or timestep limit */
    EXIT_CF_OUTPUT = 4     /* the output directory or a file in it could not be written */
};

#endif
