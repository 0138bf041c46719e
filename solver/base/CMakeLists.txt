# The base under the model: what every layer needs to speak to a user and nothing of walks.
# Input errors and the escaping of user text in them, enum tables, the one UTF-8 decoder,
# numbers as text, XML escaping, plain-text tables, and the one correlation the reports and
# tests share. The standard library and fmt only.
add_library(walk_base STATIC
  input_error.cpp
  enum_names.cpp
  utf8.cpp
  number_text.cpp
  xml.cpp
  text_table.cpp
  correlation.cpp
)
walk_layer(walk_base solver/base)
target_link_libraries(walk_base PRIVATE fmt::fmt)
