# common: what every analysis layer says and reads alike: numbers and lists
# as users write them (text_values.h) and the notes a reduction returns
# beside its result (notes.h).
add_library(grainlog_reanalysis_common src/text_values.cpp)
target_include_directories(grainlog_reanalysis_common PUBLIC include)
