# lab_expat_whole_reads.c: expat's reparse deferral off for ParaView's XML readers, preloaded
# by scripts/pvbatch. It calls expat through the dynamic linker only: its header, no link.
find_package(EXPAT REQUIRED)
add_library(lablight_expat_whole_reads MODULE lab_expat_whole_reads.c)
target_include_directories(lablight_expat_whole_reads PRIVATE ${EXPAT_INCLUDE_DIRS})
target_link_libraries(lablight_expat_whole_reads PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(lablight_expat_whole_reads PROPERTIES OUTPUT_NAME lablight-expat-whole-reads)
