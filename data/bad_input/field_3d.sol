MeshVersionFormatted 2
Dimension 3
SolAtVertices
4
1 1
1
2
3
4
End
