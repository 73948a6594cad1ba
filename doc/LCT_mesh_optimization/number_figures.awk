# Doxygen input filter of the .txt files of the manual (FILTER_PATTERNS in Doxyfile.in), run as
#   awk -f number_figures.awk FILE
# It numbers the figures of FILE in their order of appearance, as CGAL's documentation build does:
#   \cgalFigureBegin{id, file.png}  becomes  \lctFigureBegin{id,N,file.png}
#   \cgalFigureRef{id}              becomes  \lctFigureRef{id,N}
# (a reference to a figure of another file is left as it is). Lines are neither added nor removed,
# so Doxygen's warnings keep their line numbers. POSIX awk (mawk, gawk, busybox).
BEGIN {
  n = 0
  while ((getline line < ARGV[1]) > 0) {
    while (match(line, /\\cgalFigureBegin\{[ ]*[A-Za-z0-9_]+/)) {
      id = substr(line, RSTART + 17, RLENGTH - 17)
      gsub(/ /, "", id)
      if (!(id in number)) number[id] = ++n
      line = substr(line, RSTART + RLENGTH)
    }
  }
  close(ARGV[1])
}
{
  rest = $0
  out = ""
  while (match(rest, /\\cgalFigure(Begin|Ref)\{[ ]*[A-Za-z0-9_]+[ ]*[,}]/)) {
    token = substr(rest, RSTART, RLENGTH)
    out = out substr(rest, 1, RSTART - 1)
    rest = substr(rest, RSTART + RLENGTH)
    kind = (substr(token, 12, 5) == "Begin") ? "Begin" : "Ref"
    id = substr(token, (kind == "Begin") ? 18 : 16)
    last = substr(id, length(id), 1)
    id = substr(id, 1, length(id) - 1)
    gsub(/ /, "", id)
    if (id in number)
      out = out "\\lctFigure" kind "{" id "," number[id] last
    else
      out = out token
  }
  print out rest
}
