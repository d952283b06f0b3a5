# ui.TranslationsCoverEveryString: every string lupdate finds in the sources has its entry in
# each committed translation. Each .ts file is copied and brought up to date from the sources
# with the build's own lupdate options; an entry that comes out unfinished is a string the
# committed file lacks (new, or changed since), which the window would show in English.
# -DLUPDATE=... -DSOURCES=<list file> -DTS_DIR=<translations> -DWORK=<scratch folder>
cmake_policy(VERSION 3.25)
file(GLOB _translations "${TS_DIR}/*.ts")
if(NOT _translations)
  message(FATAL_ERROR "no translations in ${TS_DIR}")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_missing_anywhere FALSE)
foreach(_committed IN LISTS _translations)
  get_filename_component(_name "${_committed}" NAME)
  set(_updated "${WORK}/${_name}")
  file(COPY_FILE "${_committed}" "${_updated}")
  execute_process(
    COMMAND "${LUPDATE}" -silent -no-obsolete
            -tr-function-alias QT_TRANSLATE_NOOP+=DIAPHANE_TRANSLATE_NOOP "@${SOURCES}"
            -ts "${_updated}"
    RESULT_VARIABLE _status OUTPUT_VARIABLE _output ERROR_VARIABLE _errors)
  if(NOT _status EQUAL 0)
    message(FATAL_ERROR "lupdate failed on ${_name}: ${_output}${_errors}")
  endif()
  file(READ "${_updated}" _text)
  string(REGEX MATCHALL "<source>[^<]*</source>[ \t\r\n]*<translation type=\"unfinished\""
         _entries "${_text}")
  if(_entries)
    set(_missing_anywhere TRUE)
    list(LENGTH _entries _count)
    message(SEND_ERROR "${_name}: ${_count} string(s) of the sources have no entry")
    foreach(_entry IN LISTS _entries)
      string(REGEX REPLACE "^<source>([^<]*)</source>.*$" "\\1" _source "${_entry}")
      message("  ${_source}")
    endforeach()
  endif()
endforeach()
if(_missing_anywhere)
  message(FATAL_ERROR "run the build's update_translations target, then translate the new entries")
endif()
