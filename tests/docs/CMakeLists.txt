# The documentation: README.md's and docs/'s links.
add_test(NAME test_doc_links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_links.py ${PROJECT_SOURCE_DIR})
