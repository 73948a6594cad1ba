MeshVersionFormatted 2
Dimension 3
SolAtVertices
5
1 1
0
1
2
3
4
End
