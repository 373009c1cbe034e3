# Writes the default scenario file as C++ string literals (cmake -DIN=... -DOUT=... -P).
file(READ ${IN} text)
set(delim "srpgnc_yaml")
file(WRITE ${OUT} "// Generated from ${IN}; do not edit.\nconstexpr const char* kDefaultScenarioText = R\"${delim}(${text})${delim}\";\n")
