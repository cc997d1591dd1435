# SPDX-License-Identifier: Apache-2.0
# Man pages and bash completion of the CLI, generated at build time from the
# program's own --help (tools/cli_docs.py), so they always match the flags of
# the binary that is installed:
#
#   ${PROJECT_BINARY_DIR}/cli-docs/man1/aerolpv.1.gz, aerolpv-<subcommand>.1.gz
#       help2man (Debian's help2man) on `aerolpv --help` and on
#       `aerolpv <subcommand> --help`; gzip -9n
#   ${PROJECT_BINARY_DIR}/cli-docs/completion/aerolpv
#       a bash completion function: the subcommands, each one's flags, and the
#       choices of flags that take one of a fixed set of values
#
# Installed as share/man/man1/*.1.gz and
# share/bash-completion/completions/aerolpv (also in the .deb).
# Without help2man the man pages are left out with a warning, except under
# CI (environment variable CI set), where a missing help2man is an error.

find_program(AEROLPV_PYTHON3 NAMES python3 HINTS /usr/bin REQUIRED
  DOC "Python interpreter of the build-time generators (tools/cli_docs.py)")
find_program(AEROLPV_HELP2MAN help2man DOC "help2man (man pages from --help)")

set(AEROLPV_CLI_DOCS_DIR ${PROJECT_BINARY_DIR}/cli-docs)
set(_aerolpv_cli_docs_args)
if(AEROLPV_HELP2MAN)
  list(APPEND _aerolpv_cli_docs_args --help2man ${AEROLPV_HELP2MAN})
elseif(DEFINED ENV{CI})
  message(FATAL_ERROR "help2man not found (CI): the man pages need it (scripts/setup.sh installs it)")
else()
  message(WARNING "help2man not found: no man pages are built (scripts/setup.sh installs it)")
endif()

add_custom_command(
  OUTPUT ${AEROLPV_CLI_DOCS_DIR}/stamp
  COMMAND ${AEROLPV_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/cli_docs.py cli
          --cli $<TARGET_FILE:aerolpv_cli> --version ${PROJECT_VERSION}
          --out ${AEROLPV_CLI_DOCS_DIR} ${_aerolpv_cli_docs_args}
  DEPENDS aerolpv_cli ${PROJECT_SOURCE_DIR}/tools/cli_docs.py
  COMMENT "aerolpv: man pages and bash completion from the CLI's --help"
  VERBATIM)
add_custom_target(aerolpv_cli_docs ALL DEPENDS ${AEROLPV_CLI_DOCS_DIR}/stamp)
unset(_aerolpv_cli_docs_args)

if(AEROLPV_HELP2MAN)
  install(DIRECTORY ${AEROLPV_CLI_DOCS_DIR}/man1/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES ${AEROLPV_CLI_DOCS_DIR}/completion/aerolpv
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
