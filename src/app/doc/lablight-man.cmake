# The man page: help2man on the program's --help with lablight.h2m's sections, then
# left-adjusted, as groff can justify no line of --light's long forms (lintian's
# groff-message): `.ad l` for groff 1.22 (bookworm), the string AD for 1.23 (trixie), whose
# paragraphs set the adjustment from it.
#   cmake -DHELP2MAN=... -DPROGRAM=... -DINCLUDE=... -DOUTPUT=... -P lablight-man.cmake
execute_process(COMMAND ${HELP2MAN} --no-info --include=${INCLUDE} --output=${OUTPUT}.new ${PROGRAM}
  RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "help2man ${PROGRAM}: ${failed}")
endif()
file(READ ${OUTPUT}.new page)
string(REGEX REPLACE "(\n\\.TH [^\n]*\n)" "\\1.ad l\n.ds AD l\n" page "${page}")
file(WRITE ${OUTPUT} "${page}")
file(REMOVE ${OUTPUT}.new)
