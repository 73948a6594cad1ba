MeshVersionFormatted 2
Dimension 2
SolAtVertices
4
1 1
1
2
3
4
End
