MeshVersionFormatted 2
Dimension 2
SolAtVertices
3
1 1
1
2
3
End
