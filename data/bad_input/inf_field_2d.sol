MeshVersionFormatted 2
Dimension 2
SolAtVertices
4
1 1
1
2
inf
4
End
