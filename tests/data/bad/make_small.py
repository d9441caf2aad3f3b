#!/usr/bin/env python3
# Writes the small files of the hostile-input corpus (tests/data/bad/) and MANIFEST.tsv, the list of every
# input with its expected outcome (tests/corpus/corpus_test.cpp). Edit a case here and rerun it:
#   python3 tests/data/bad/make_small.py
# The large inputs are written at test time by make_large.sh.
import os, json, struct, copy
root=os.path.dirname(os.path.abspath(__file__))
M=[]  # (file, reader, commands, expect)
def w(rel, data, reader, expect, commands='*'):
    p=os.path.join(root,rel); os.makedirs(os.path.dirname(p),exist_ok=True)
    if isinstance(data,str): data=data.encode('latin-1')
    open(p,'wb').write(data)
    M.append((rel,reader,commands,expect))
def m(rel, reader, expect, commands='*'): M.append((rel,reader,commands,expect))

# ---------------- OFF
T="OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
w('off/empty.off','', 'mesh','empty file')
w('off/only_comments.off','# nothing\n\n# here\n','mesh','no OFF header')
w('off/bad_header.off','OFX\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n','mesh',":1: expected the OFF header, found 'OFX'")
w('off/binary_variant.off','OFF BINARY\n','mesh',':1: binary OFF is not supported')
w('off/4off.off','4OFF\n3 1 0\n','mesh',":1: unsupported OFF variant '4OFF'")
w('off/no_counts.off','OFF\n','mesh','file ends before the vertex and face counts')
w('off/negative_count.off','OFF\n-3 1 0\n','mesh',":2: count '-3' is not a non-negative integer")
w('off/huge_count.off','OFF\n99999999999999999999 1 0\n','mesh',":2: count '99999999999999999999' is not a non-negative integer")
w('off/int_max_counts.off','OFF\n2147483647 2147483647 0\n0 0 0\n','mesh','file ends after 1 of 2147483647 vertices')
w('off/one_count.off','OFF\n3\n','mesh',":2: expected the counts 'vertices faces [edges]', found 1 value(s)")
w('off/four_counts.off','OFF\n3 1 0 7\n','mesh',":2: expected the counts 'vertices faces [edges]', found 4 value(s)")
w('off/zero_vertices.off','OFF\n0 1 0\n','mesh',':2: the header announces no vertices')
w('off/zero_faces.off','OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n','mesh',':2: the header announces no faces')
w('off/truncated_vertices.off','OFF\n4 2 0\n0 0 0\n1 0 0\n','mesh','file ends after 2 of 4 vertices (truncated?)')
w('off/truncated_faces.off',T+'3 0 1 2\n','mesh','file ends after 1 of 2 faces (truncated?)')
w('off/vertex_nan.off','OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n','mesh',":4: vertex 1 has a non-finite coordinate 'nan'")
w('off/vertex_inf.off','OFF\n3 1 0\n0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n','mesh',":4: vertex 1 has a non-finite coordinate '-inf'")
w('off/vertex_1e999.off','OFF\n3 1 0\n0 0 0\n1 0 1e999\n0 1 0\n3 0 1 2\n','mesh',":4: vertex 1: '1e999' is not a finite number")
w('off/vertex_abc.off','OFF\n3 1 0\n0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n','mesh',":4: vertex 1: 'abc' is not a number")
w('off/vertex_two_values.off','OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n','mesh',":4: vertex 1: expected 'x y z', found 2 value(s)")
w('off/face_out_of_range.off',T+'3 0 1 2\n3 0 2 9\n','mesh',':8: face 1 refers to vertex 9, but there are only 4 vertices')
w('off/face_negative_index.off',T+'3 0 1 2\n3 0 -1 3\n','mesh',':8: face 1 refers to vertex -1')
w('off/face_two_vertices.off',T+'3 0 1 2\n2 0 1\n','mesh',':8: face 1 has 2 vertices (at least 3 needed)')
w('off/face_too_few_indices.off',T+'4 0 1 2\n3 0 2 3\n','mesh',':7: face 0: expects 4 vertex indices, found 3')
w('off/face_index_float.off',T+'3 0 1 2.5\n3 0 2 3\n','mesh',":7: face 0: vertex index '2.5' is not an integer")
w('off/face_huge_count.off',T+'2147483647 0 1 2\n3 0 2 3\n','mesh',':7: face 0: expects 2147483647 vertex indices, found 3')
w('off/face_count_not_int.off',T+'x 0 1 2\n3 0 2 3\n','mesh',":7: face 0: vertex count 'x' is not an integer")
w('off/extra_data.off',T+'3 0 1 2\n3 0 2 3\n3 0 1 3\n','mesh',':9: unexpected data after the last of 2 faces')
w('off/all_degenerate.off',T+'3 0 0 1\n3 2 2 2\n','mesh','no face left after dropping 2 degenerate face(s)')
w('off/vertex_count_too_small.off','OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n','mesh','(a vertex line? the vertex count in the header, 3, may be too small)')
w('off/nul_bytes.off','OFF\n3 1 0\n0 0 0\x00\x00\n1 0 0\n0 1 0\n3 0 1 2\n','mesh',"vertex 0: '0??' is not a number")
w('off/binary_garbage.off',bytes(range(256))*4,'mesh','expected the OFF header')
w('off/index_overflow.off',T+'3 0 1 99999999999999999999\n3 0 2 3\n','mesh',":7: face 0: vertex index '99999999999999999999' is not an integer")
w('off/crlf_bad_vertex.off','OFF\r\n3 1 0\r\n0 0 0\r\n1 0 x\r\n0 1 0\r\n3 0 1 2\r\n','mesh',":4: vertex 1: 'x' is not a number")
w('off/bom_ok.off','\xef\xbb\xbfOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n','mesh','ok','info,editor')
w('off/huge_coordinates_ok.off','OFF\n3 1 0\n0 0 0\n1e300 0 0\n0 1e300 0\n3 0 1 2\n','mesh','ok','info,editor')

# ---------------- OBJ
w('obj/empty.obj','','mesh','empty file')
w('obj/bom_ok.obj','\xef\xbb\xbfv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n','mesh','ok','info,editor')
w('obj/binary_garbage.obj',b'\x7fELF\x02\x01\x01'+bytes(200),'mesh',"is not an OBJ statement")
w('obj/no_vertices.obj','# nothing\ng group\n','mesh',"no vertex ('v') lines")
w('obj/only_vertices.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\n','mesh','contains no faces')
w('obj/v_two_values.obj','v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n','mesh',":2: vertex 1: expected 'v x y z', found 2 value(s)")
w('obj/v_nan.obj','v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n','mesh',":2: vertex 1 has a non-finite coordinate 'nan'")
w('obj/v_abc.obj','v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n','mesh',":2: vertex 1: 'abc' is not a number")
w('obj/v_1e999.obj','v 0 0 0\nv 1 1e999 0\nv 0 1 0\nf 1 2 3\n','mesh',":2: vertex 1: '1e999' is not a finite number")
w('obj/f_zero_index.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n','mesh',":4: face 0: '0' is not a vertex reference")
w('obj/f_out_of_range.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n','mesh',':4: face 0 refers to vertex 99 (1-based), but there are only 3 vertices')
w('obj/f_negative_out_of_range.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -9\n','mesh',':4: face 0 refers to vertex')
w('obj/f_two_corners.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n','mesh',':4: face 0 has 2 vertices (at least 3 needed)')
w('obj/f_bad_reference.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\nf a/1 2 3\n','mesh',":4: face 0: 'a/1' is not a vertex reference")
w('obj/f_huge_index.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\nf 99999999999999999999 2 3\n','mesh',":4: face 0: '99999999999999999999' is not a vertex reference")
w('obj/continuation_at_end.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\','mesh','contains no faces')
w('obj/degenerate_only.obj','v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\nf 3 3 3\n','mesh','no face left after dropping 2 degenerate face(s)')
w('obj/punctuation_statement.obj','v( 0 0 0\n','mesh',":1: 'v(' is not an OBJ statement")
w('obj/lines_only.obj','v 0 0 0\nv 1 0 0\nl 1 2\n','mesh','contains no faces')
w('obj/nul_in_number.obj','v 0 0 0\nv 1 0\x00 0\nv 0 1 0\nf 1 2 3\n','mesh',":2: vertex 1: '0?' is not a number")

# ---------------- PLY ascii
PH='ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
w('ply/empty.ply','','mesh','empty file')
w('ply/not_ply.ply','PLY\nformat ascii 1.0\n','mesh',":1: not a PLY file (first line is not 'ply')")
w('ply/no_format.ply','ply\nelement vertex 3\nproperty float x\nend_header\n','mesh',"the header has no 'format' line")
w('ply/bad_format.ply','ply\nformat binary_middle_endian 1.0\nend_header\n','mesh',":2: unknown PLY format 'binary_middle_endian'")
w('ply/format_fields.ply','ply\nformat ascii\nend_header\n','mesh',":2: expected 'format ascii|binary_little_endian|binary_big_endian 1.0'")
w('ply/no_end_header.ply','ply\nformat ascii 1.0\nelement vertex 3\n','mesh',"file ends in the header (no 'end_header')")
w('ply/element_negative.ply','ply\nformat ascii 1.0\nelement vertex -3\nend_header\n','mesh',":3: expected 'element NAME COUNT' with a non-negative count")
w('ply/element_huge.ply','ply\nformat ascii 1.0\nelement vertex 2147483648\nend_header\n','mesh',":3: expected 'element NAME COUNT'")
w('ply/property_first.ply','ply\nformat ascii 1.0\nproperty float x\nend_header\n','mesh',':3: property before any element')
w('ply/unknown_type.ply','ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\nend_header\n','mesh',":4: unknown type 'float128'")
w('ply/list_float_count.ply','ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\nend_header\n','mesh',':4: a list count must have an integer type')
w('ply/bad_property.ply','ply\nformat ascii 1.0\nelement vertex 3\nproperty float\nend_header\n','mesh',":4: expected 'property TYPE NAME'")
w('ply/unknown_header_line.ply','ply\nformat ascii 1.0\nbogus line here\nend_header\n','mesh',":3: unknown header line 'bogus line here'")
w('ply/no_vertex_element.ply','ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n3 0 1 2\n','mesh','the header declares no vertices')
w('ply/no_xyz.ply','ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n','mesh','the vertex element lacks an x, y or z property')
w('ply/no_faces.ply','ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n','mesh','point clouds are not meshes')
w('ply/vertex_nan.ply',PH+'0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n','mesh',':11: vertex 1 has a non-finite coordinate')
w('ply/vertex_abc.ply',PH+'0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n','mesh',":11: vertex 1: 'abc' is not a number")
w('ply/vertex_1e999.ply',PH+'0 0 0\n1 1e999 0\n0 1 0\n3 0 1 2\n','mesh',":11: vertex 1: '1e999' is not a finite number")
w('ply/short_line.ply',PH+'0 0 0\n1 0\n0 1 0\n3 0 1 2\n','mesh',':11: vertex 1: the line ends before all properties were read')
w('ply/long_line.ply',PH+'0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n','mesh',":11: vertex 1: 1 value(s) more than the header's properties declare")
w('ply/truncated.ply',PH+'0 0 0\n1 0 0\n','mesh','file ends in vertex 2 (truncated?)')
w('ply/list_length_huge.ply',PH+'0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n','mesh',':13: face 0: the line ends before all properties were read')
w('ply/list_length_negative.ply',PH.replace('uchar','int')+'0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n','mesh',':13: face 0: bad list length')
w('ply/face_out_of_range.ply',PH+'0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n','mesh',':13: face 0 refers to vertex 7, but there are only 3 vertices')
w('ply/face_index_float.ply',PH.replace('uchar int','uchar float')+'0 0 0\n1 0 0\n0 1 0\n3 0 1 1.5\n','mesh',':13: face 0: vertex index 1.500000 is not an integer')
w('ply/face_two.ply',PH+'0 0 0\n1 0 0\n0 1 0\n2 0 1\n','mesh',':13: face 0 has 2 vertices (at least 3 needed)')
w('ply/extra_data.ply',PH+'0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n','mesh',"unexpected data after the last element")
w('ply/int_max_vertices.ply',PH.replace('vertex 3','vertex 2147483647')+'0 0 0\n','mesh','file ends in vertex 1 (truncated?)')
w('ply/all_degenerate.ply',PH+'0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n','mesh','no face left after dropping 1 degenerate face(s)')

# ---------------- PLY binary
def bply(endian, nv, nf, verts, faces, vtype='float', itype='int', ctype='uchar', trunc=None):
    h='ply\nformat binary_%s_endian 1.0\nelement vertex %d\nproperty %s x\nproperty %s y\nproperty %s z\nelement face %d\nproperty list %s %s vertex_indices\nend_header\n'%(endian,nv,vtype,vtype,vtype,nf,ctype,itype)
    e='<' if endian=='little' else '>'
    fc={'float':'f','double':'d','int':'i','uchar':'B','char':'b','uint':'I','short':'h'}
    b=h.encode()
    for v in verts: b+=struct.pack(e+fc[vtype]*3,*v)
    for f in faces: b+=struct.pack(e+fc[ctype],f[0])+struct.pack(e+fc[itype]*len(f[1:]),*f[1:])
    if trunc: b=b[:len(b)-trunc]
    return b
V3=[(0,0,0),(1,0,0),(0,1,0)]
w('ply/bin_truncated_vertices_le.ply',bply('little',3,1,V3[:2],[]),'mesh','file ends in vertex 2 (truncated?)')
w('ply/bin_truncated_faces_be.ply',bply('big',3,1,V3,[(3,0,1,2)],trunc=3),'mesh','file ends in face 0 (truncated?)')
w('ply/bin_nan_le.ply',bply('little',3,1,[(0,0,0),(float('nan'),0,0),(0,1,0)],[(3,0,1,2)]),'mesh','vertex 1 has a non-finite coordinate')
w('ply/bin_inf_be.ply',bply('big',3,1,[(0,0,0),(1,float('inf'),0),(0,1,0)],[(3,0,1,2)],vtype='double'),'mesh','vertex 1 has a non-finite coordinate')
w('ply/bin_index_range_le.ply',bply('little',3,1,V3,[(3,0,1,5)]),'mesh','face 0 refers to vertex 5, but there are only 3 vertices')
w('ply/bin_index_negative_le.ply',bply('little',3,1,V3,[(3,0,1,-1)]),'mesh','face 0 refers to vertex -1')
w('ply/bin_list_uint_huge_le.ply',bply('little',3,1,V3,[(4000000000,0,1,2)],ctype='uint'),'mesh','face 0: bad list length')
w('ply/bin_list_char_negative_le.ply',bply('little',3,1,V3,[(-1,0,1,2)],ctype='char'),'mesh','face 0: bad list length')
w('ply/bin_int_max_vertices_le.ply',bply('little',2147483647,1,V3,[(3,0,1,2)]),'mesh','file ends in vertex 4 (truncated?)')
w('ply/bin_face_index_float_le.ply',bply('little',3,1,V3,[(3,0.0,1.0,1.5)],itype='float'),'mesh','face 0: vertex index 1.500000 is not an integer')
w('ply/bin_all_degenerate_be.ply',bply('big',3,1,V3,[(3,1,1,1)]),'mesh','no face left after dropping 1 degenerate face(s)')
w('ply/bin_header_only_le.ply',bply('little',3,1,[],[]),'mesh','file ends in vertex 0 (truncated?)')

# ---------------- STL ascii
F1='facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\n'
w('stl/ascii_empty.stl','','mesh','empty file')
w('stl/ascii_truncated.stl','solid t\n'+F1+'facet normal 0 0 1\n outer loop\n  vertex 1 0 0\n  vertex 1 1','mesh','file ends in facet 1 (truncated?)')
w('stl/ascii_no_endsolid.stl','solid t\n'+F1,'mesh',"file ends before 'endsolid' (truncated?)")
w('stl/ascii_nan.stl','solid t\n'+F1.replace('vertex 1 0 0','vertex nan 0 0')+'endsolid t\n','mesh',":5: facet 0 vertex 1 has a non-finite coordinate 'nan'")
w('stl/ascii_abc.stl','solid t\n'+F1.replace('vertex 1 0 0','vertex 1 abc 0')+'endsolid t\n','mesh',":5: facet 0 vertex 1: 'abc' is not a number")
w('stl/ascii_1e999.stl','solid t\n'+F1.replace('vertex 0 1 0','vertex 0 1 1e999')+'endsolid t\n','mesh',":6: facet 0 vertex 2: '1e999' is not a finite number")
w('stl/ascii_inf.stl','solid t\n'+F1.replace('vertex 0 1 0','vertex 0 -inf 0')+'endsolid t\n','mesh',":6: facet 0 vertex 2 has a non-finite coordinate '-inf'")
w('stl/ascii_normal_abc.stl','solid t\n'+F1.replace('normal 0 0 1','normal 0 x 1')+'endsolid t\n','mesh',":2: facet 0 normal: 'x' is not a number")
w('stl/ascii_missing_outer.stl','solid t\nfacet normal 0 0 1\n  vertex 0 0 0\nendsolid t\n','mesh',":3: expected 'outer' in facet 0, found 'vertex'")
w('stl/ascii_missing_endloop.stl','solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\nendfacet\nendsolid t\n','mesh',":7: expected 'vertex' or 'endloop' in facet 0, found 'endfacet'")
w('stl/ascii_two_vertices.stl','solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n endloop\nendfacet\nendsolid t\n','mesh',':6: facet 0 has 2 vertices (at least 3 needed)')
w('stl/ascii_junk_after_solid.stl','solid t\n'+F1+'garbage\nendsolid t\n','mesh',":9: expected 'facet' or 'endsolid', found 'garbage'")
w('stl/ascii_no_facets.stl','solid nothing\nendsolid nothing\n','mesh','contains no facets')
w('stl/ascii_all_degenerate.stl','solid t\n'+F1.replace('vertex 1 0 0','vertex 0 0 0')+'endsolid t\n','mesh','no face left after dropping 1 degenerate face(s)')
w('stl/ascii_missing_coordinate.stl','solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid t\n','mesh',":5: facet 0 vertex 0: 'vertex' is not a number")
w('stl/ascii_uppercase_ok.stl','SOLID T\n'+F1.upper()+'ENDSOLID T\n','mesh','ok','info')
w('stl/ascii_two_solids_ok.stl','solid a\n'+F1+'endsolid a\nsolid b\n'+F1.replace('vertex 0 1 0','vertex 0 1 1')+'endsolid b\n','mesh','ok','info')
# ---------------- STL binary
def bstl(n, tris, extra=b''):
    b=b'binary stl'.ljust(80,b' ')+struct.pack('<I',n)
    for t in tris: b+=struct.pack('<3f',0,0,1)+struct.pack('<9f',*t)+b'\0\0'
    return b+extra
TR=(0,0,0,1,0,0,0,1,0)
w('stl/bin_truncated.stl',bstl(5,[TR]),'mesh','announces 5 facets (334 bytes) but has 134 bytes (truncated?)')
w('stl/bin_count_huge.stl',bstl(0xffffffff,[]),'mesh','announces 4294967295 facets')
w('stl/bin_nan.stl',bstl(1,[(0,0,0,float('nan'),0,0,0,1,0)]),'mesh','facet 0 vertex 1 has a non-finite coordinate')
w('stl/bin_inf.stl',bstl(2,[TR,(0,0,0,1,0,0,0,float('-inf'),0)]),'mesh','facet 1 vertex 2 has a non-finite coordinate')
w('stl/bin_too_short.stl',b'\x01\x02\x03'*10,'mesh','too short for a binary STL')
w('stl/bin_zero_facets.stl',bstl(0,[]),'mesh','contains no facets')
w('stl/bin_all_degenerate.stl',bstl(1,[(0,0,0,0,0,0,0,1,0)]),'mesh','no face left after dropping 1 degenerate face(s)')
w('stl/bin_solid_header_ok.stl',b'solid but binary'.ljust(80,b' ')+struct.pack('<I',1)+struct.pack('<3f',0,0,1)+struct.pack('<9f',*TR)+b'\0\0','mesh','ok','info')

# ---------------- Assimp formats
w('assimp/garbage.fbx',b'Kaydara FBX Binary  \x00\x1a\x00'+bytes(60),'mesh','cannot read it')
w('assimp/empty.gltf','','mesh','empty file')
w('assimp/not_json.gltf','{ this is not json','mesh','cannot read it')
w('assimp/missing_buffer.gltf',json.dumps({"asset":{"version":"2.0"},"buffers":[{"uri":"nope.bin","byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0}),'mesh','missing_buffer.gltf')
w('assimp/huge_accessor.gltf',json.dumps({"asset":{"version":"2.0"},"buffers":[{"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA","byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,"componentType":5126,"count":2000000000,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0}),'mesh','huge_accessor.gltf')
w('assimp/truncated.glb',b'glTF\x02\x00\x00\x00\x00\x10\x00\x00'+b'\x10\x00\x00\x00JSON{"asset":','mesh','cannot read it')
w('assimp/garbage.dae','<?xml version="1.0"?>\n<COLLADA><library_geometries><geometry><mesh><source count="-5">','mesh','cannot read it')
w('assimp/garbage.3ds',b'MM\xff\xff\xff\x7f'+bytes(40),'mesh','garbage.3ds')
w('assimp/no_triangles.gltf',json.dumps({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{}],"scene":0}),'mesh','no_triangles.gltf')
w('assimp/garbage.x','xof 0303txt 0032\nMesh { 99999999; 1.0;','mesh','DirectX .x files are not read')
w('assimp/empty.fbx','','mesh','empty file')
w('assimp/unknown.xyz123','v 0 0 0','mesh',"unsupported mesh format '.xyz123'")
w('assimp/no_extension','OFF\n3 1 0\n','mesh',"unsupported mesh format '(no extension)'")

# ---------------- skeleton text
H='node_name x y z previous_node_name\n'
w('skeleton/empty.txt','','skeleton','no joints (empty skeleton file)')
w('skeleton/only_header.txt',H,'skeleton','no joints (empty skeleton file)')
w('skeleton/garbage.txt','hello world\n','skeleton',":1: garbage: expected a joint line")
w('skeleton/missing_fields.txt','0 root 0 0\n','skeleton',":1: missing fields")
w('skeleton/no_coordinates.txt','0 root a b c d\n','skeleton',':1: missing or non-numeric coordinates')
w('skeleton/nan_coordinate.txt','0 root 0 nan 0\n1 tip 0 1 0 root\n','skeleton',":1: non-finite y coordinate 'nan' of joint 'root'")
w('skeleton/1e999_coordinate.txt','0 root 0 0 0\n1 tip 0 1e999 0 root\n','skeleton',":2: non-finite y coordinate '1e999' of joint 'tip'")
w('skeleton/duplicate_index.txt','0 root 0 0 0\n0 tip 0 1 0 root\n','skeleton',':2: joint index 0 is used twice (also on line 1)')
w('skeleton/duplicate_name.txt','0 root 0 0 0\n1 a 0 1 0 root\n2 a 0 2 0 root\n','skeleton',":3: joint name 'a' is used twice (also on line 2)")
w('skeleton/unknown_parent.txt','0 root 0 0 0\n1 tip 0 1 0 nobody\n','skeleton',":2: parent 'nobody' of joint 'tip' is not defined")
w('skeleton/own_parent.txt','0 root 0 0 0\n1 tip 0 1 0 tip\n','skeleton',":2: joint 'tip' is its own parent")
w('skeleton/two_roots.txt','0 root 0 0 0\n1 other 0 1 0\n','skeleton',":2: joint 'other' has no parent, but joint 'root' (line 1) is already the root")
w('skeleton/cycle_no_root.txt','0 a 0 0 0 b\n1 b 0 1 0 a\n','skeleton',":1: no root joint (every joint has a parent)")
w('skeleton/cycle.txt','0 root 0 0 0\n1 a 0 1 0 c\n2 b 0 2 0 a\n3 c 0 3 0 b\n','skeleton',":2: joint 'a' is on a parent cycle 'a' -> 'c' -> 'b' -> 'a'")
w('skeleton/negative_index.txt','-1 root 0 0 0\n','skeleton',':1: joint index -1 is out of range')
w('skeleton/float_index.txt','0.5 root 0 0 0\n','skeleton',":1: joint index '0.5' is not a whole number")
w('skeleton/huge_index.txt','99999999999999999999 root 0 0 0\n','skeleton',":1: joint index '99999999999999999999' is not a whole number")
w('skeleton/nul_bytes.txt','0 ro\x00ot 0 0 0\n1 tip 0 1 0 ro\x00ot\n','skeleton','ok','pseudo')
w('skeleton/binary_garbage.txt',bytes(range(1,256))*3,'skeleton','garbage')
w('skeleton/one_joint.txt','0 root 0 0 0\n','skeleton','the skeleton has no bone','pseudo,rig')
w('skeleton/zero_length_bone.txt','0 root 0 0 0\n1 tip 0 0 0 root\n','skeleton','has zero length','pseudo,rig')
# ---------------- Pinocchio
w('skeleton/pinocchio_huge_parent.out','0 0 0 0 -1\n1 0 1 0 99999999999999999999\n','skeleton',":2: parent index '99999999999999999999' of joint 1 is not a joint index or -1")
w('skeleton/pinocchio_parent_minus2.out','0 0 0 0 -1\n1 0 1 0 -2\n','skeleton',":2: parent index '-2' of joint 1 is not a joint index or -1")
w('skeleton/pinocchio_unknown_parent.out','0 0 0 0 -1\n1 0 1 0 7\n','skeleton',':2: parent index 7 of joint 1 is not defined')
w('skeleton/pinocchio_duplicate.out','0 0 0 0 -1\n0 0 1 0 0\n','skeleton',':2: joint index 0 is used twice (also on line 1)')
w('skeleton/pinocchio_nan.out','0 0 0 0 -1\n1 0 nan 0 0\n','skeleton',":2: non-finite y coordinate 'nan' of joint 1")
w('skeleton/pinocchio_cycle.out','0 0 0 0 1\n1 0 1 0 0\n','skeleton','no root joint (every joint has a parent)')
w('skeleton/pinocchio_two_roots.out','0 0 0 0 -1\n1 0 1 0 -1\n','skeleton',":2: joint 'joint1' has no parent")
w('skeleton/pinocchio_own_parent.out','0 0 0 0 -1\n1 0 1 0 1\n','skeleton',":2: joint 'joint1' is its own parent")
w('skeleton/pinocchio_huge_index.out','99999999999999999999 0 0 0 -1\n','skeleton',"joint index '99999999999999999999' is not a non-negative whole number")
w('skeleton/pinocchio_1e999.out','0 0 0 0 -1\n1 0 1e999 0 0\n','skeleton',":2: non-finite y coordinate '1e999' of joint 1")

# ---------------- constraints
w('constraints/empty.constraints','','constraints','no constraint in the file')
w('constraints/garbage.constraints','hello\n','constraints',":1: expected 'index x y z', got 'hello'")
w('constraints/out_of_range.constraints','500 0 0 0\n','constraints',':1: vertex index 500 is out of range (the mesh has 110 vertices)')
w('constraints/negative.constraints','-1 0 0 0\n','constraints',':1: vertex index -1 is out of range')
w('constraints/float_index.constraints','1.5 0 0 0\n','constraints',":1: vertex index '1.5' is not a whole number")
w('constraints/nan.constraints','0 nan 0 0\n','constraints',":1: coordinate 'nan' is not finite")
w('constraints/1e999.constraints','0 1e999 0 0\n','constraints',":1: coordinate '1e999' is not a number")
w('constraints/extra_field.constraints','0 0 0 0 9\n','constraints',":1: unexpected '9' after 'index x y z'")
w('constraints/duplicate.constraints','0 0 0 0\n0 1 1 1\n','constraints',':2: vertex 0 is already constrained on line 1')
w('constraints/missing_field.constraints','0 0 0\n','constraints',":1: expected 'index x y z'")
w('constraints/huge_index.constraints','99999999999999999999 0 0 0\n','constraints',":1: vertex index '99999999999999999999' is not a whole number")
# finite, but no float32 file holds the deformed surface: once written with exit 0
w('constraints/target_1e300.constraints','0 0.2 -1 0\n100 1e300 1 0\n','constraints',"target_1e300.constraints: the target of vertex 100 reaches 1e+300 m, beyond the ±1e15 m that a file can hold")

# ---------------- attachment (110 vertices, 2 bones)
good=''.join('0.5 0.5\n' for _ in range(110))
w('attachment/empty.out','','attachment','empty.out')
w('attachment/too_few_rows.out','0.5 0.5\n'*10,'attachment','too_few_rows.out')
w('attachment/too_many_rows.out','0.5 0.5\n'*111,'attachment','too_many_rows.out')
w('attachment/too_many_columns.out','0.5 0.5 0.5\n'*110,'attachment',':1: has 3 weights, expected 2 (one per bone)')
w('attachment/nan.out','nan 0.5\n'+'0.5 0.5\n'*109,'attachment',":1: weight 1 ('nan') is not finite")
w('attachment/1e999.out','1e999 0.5\n'+'0.5 0.5\n'*109,'attachment',":1: weight 1 ('1e999') is out of range")
w('attachment/negative.out','-0.5 0.5\n'+'0.5 0.5\n'*109,'attachment',':1: weight 1 (-0.5) is negative')
w('attachment/abc.out','abc 0.5\n'+'0.5 0.5\n'*109,'attachment',":1: weight 1 ('abc') is not a number")
w('attachment/all_zero_row.out','0 0\n'+'0.5 0.5\n'*109,'attachment','all_zero_row.out:1')
w('attachment/binary.out',bytes(range(256))*3,'attachment','binary.out:1')

# ---------------- projects
base=json.load(open(os.path.join(root,'base/tube.zoo')))
def proj(rel, mutate, expect, commands='*', raw=None, mesh='../base/tube.off'):
    p=copy.deepcopy(base); p['mesh']=mesh; p['weights'].pop('cache',None); p['weights'].pop('cache_checksum',None)
    if mutate: mutate(p)
    data = raw if raw is not None else json.dumps(p,indent=2)
    w(rel,data,'project',expect,commands)
def setk(path,val):
    def f(p):
        o=p
        for k in path[:-1]: o=o[k]
        if val is DEL: del o[path[-1]]
        else: o[path[-1]]=val
    return f
DEL=object()
proj('zoo/empty.zoo',None,'empty.zoo',raw='')
proj('zoo/not_json.zoo',None,'not_json.zoo',raw='this is not JSON')
proj('zoo/truncated.zoo',None,'truncated.zoo',raw=json.dumps(base)[:200])
proj('zoo/array_root.zoo',None,'array_root.zoo',raw='[1,2,3]')
proj('zoo/wrong_format.zoo',setk(['format'],'something-else'),'/format')
proj('zoo/newer_version.zoo',setk(['version'],99),'written by a newer ZooWorld')
proj('zoo/version_string.zoo',setk(['version'],'one'),'/version')
proj('zoo/no_mesh.zoo',setk(['mesh'],DEL),'missing field "mesh"')
proj('zoo/mesh_missing.zoo',None,'/mesh',mesh='no_such_mesh.off')
proj('zoo/mesh_is_folder.zoo',None,'/mesh',mesh='../base')
proj('zoo/mesh_dev_zero.zoo',None,'/mesh',mesh='/dev/zero')
proj('zoo/up_w.zoo',setk(['up'],'W'),'/up')
proj('zoo/metres_negative.zoo',setk(['metres_per_unit'],-1),'/metres_per_unit')
proj('zoo/no_joints.zoo',setk(['skeleton','joints'],[]),'/skeleton')
proj('zoo/duplicate_joint.zoo',lambda p:p['skeleton']['joints'][2].__setitem__('name','mid'),'/skeleton/joints/2')
proj('zoo/unknown_parent.zoo',lambda p:p['skeleton']['joints'][2].__setitem__('parent','nobody'),'/skeleton/joints/2')
proj('zoo/joint_position_string.zoo',lambda p:p['skeleton']['joints'][1].__setitem__('position','here'),'/skeleton/joints/1/position')
proj('zoo/number_1e999.zoo',None,'number_1e999.zoo',raw=json.dumps(base,indent=2).replace('"metres_per_unit": 1.0','"metres_per_unit": 1e999'))
proj('zoo/joint_1e999.zoo',None,'joint_1e999.zoo',raw=json.dumps(dict(base,mesh='../base/tube.off'),indent=2).replace('-0.9','-1e999',1))
proj('zoo/skinning_bad.zoo',setk(['skinning'],'xyz'),'/skinning')
proj('zoo/arap_iterations_negative.zoo',setk(['arap','iterations'],-1),'/arap/iterations')
proj('zoo/influences_zero.zoo',setk(['weights','influences'],0),'/weights/influences')
proj('zoo/delta_negative.zoo',setk(['pseudo_mesh','delta'],-1),'/pseudo_mesh/delta')
proj('zoo/handle_unknown_joint.zoo',setk(['handles'],[{"joint":"nobody"}]),'/handles/0')
proj('zoo/anim_fps_zero.zoo',setk(['animation','fps'],0),'/animation/fps','frame,export,editor')
proj('zoo/anim_first_after_last.zoo',setk(['animation','first_frame'],20),'/animation','frame,export,editor')
proj('zoo/anim_frame_huge.zoo',setk(['animation','last_frame'],1000000000),'/animation/last_frame','frame,export,editor')
proj('zoo/anim_first_negative_huge.zoo',setk(['animation','first_frame'],-1000000000),'/animation/first_frame','frame,export,editor')
proj('zoo/anim_frame_overflow.zoo',setk(['animation','last_frame'],99999999999),'/animation/last_frame','frame,export,editor')
proj('zoo/anim_key_1e300.zoo',lambda p:p['animation']['tracks'][1]['keys'][1].__setitem__('position',[1e300,0,0]),"frame 1, bone 'tip' reaches",'export')
m('zoo/anim_key_1e300.zoo','project','ok','editor')  # the editor shows the rest pose with a warning (ui_hostile_view_test)
# `pose --frame 3` of it: once a .obj of 3.75e299 coordinates with exit 0 (no float32 file or viewer holds them)
m('zoo/anim_key_1e300.zoo','project',"frame 3: joint 'tip' (a keyed handle) reaches 3.75e+299 m, beyond the ±1e15 m that a file can hold",'frame')
m('zoo/handle_target_huge.zoo','project','the project has no animation to export','export')
m('zoo/handle_target_huge.zoo','project','ok','editor')
# its saved pose through `pose`: once 1e300 vertices written with exit 0
m('zoo/handle_target_huge.zoo','project',"the saved pose: joint 'tip' (a handle) reaches 1e+300 m",'pose')
# written by hand (rotation keys, Bézier handles, extrapolation)
m('zoo/anim_rotation_zero.zoo','project','/animation/tracks/1/rotation_keys/0/rotation','frame,export,editor')
m('zoo/anim_rotation_huge.zoo','project','/animation/tracks/1/rotation_keys/0/rotation','frame,export,editor')
m('zoo/anim_handle_backwards.zoo','project','/animation/tracks/1/keys/0/handles/0/left','frame,export,editor')
m('zoo/anim_extrapolation_bad.zoo','project','/animation/tracks/1/extrapolation','frame,export,editor')
m('zoo/anim_rotation_leaf.zoo','project','no child bone to rotate','frame,export')
proj('zoo/anim_unknown_joint.zoo',lambda p:p['animation']['tracks'][1].__setitem__('joint','nobody'),"joint 'nobody'",'frame,export')  # the editor does not refuse it yet
proj('zoo/anim_keys_not_array.zoo',lambda p:p['animation']['tracks'][1].__setitem__('keys',7),'/animation/tracks/1/keys','frame,export,editor')
proj('zoo/anim_bad_interpolation.zoo',lambda p:p['animation']['tracks'][1]['keys'][0].__setitem__('interpolation','bouncy'),'/animation/tracks/1/keys/0','frame,export,editor')
proj('zoo/anim_key_frame_float.zoo',lambda p:p['animation']['tracks'][1]['keys'][0].__setitem__('frame',1.5),'ok','frame,export')  # a key between frames is valid (keys are at real-valued frames)
proj('zoo/anim_duplicate_key.zoo',lambda p:p['animation']['tracks'][1]['keys'][1].__setitem__('frame',0),'/animation/tracks/1/keys/1','frame,export,editor')
proj('zoo/anim_key_frame_huge.zoo',lambda p:p['animation']['tracks'][1]['keys'][1].__setitem__('frame',2000000000),'/animation/tracks/1/keys/1','frame,export,editor')
proj('zoo/vertex_offset_range.zoo',setk(['pseudo_mesh','vertex_offsets'],[{"vertex":5000,"offset":[0,0,0]}]),'/pseudo_mesh/vertex_offsets/0')
proj('zoo/binary_garbage.zoo',None,'binary_garbage.zoo',raw=bytes(range(256)))
proj('zoo/utf8_invalid.zoo',None,'utf8_invalid.zoo',raw=json.dumps(base,indent=2).replace('"tip"','"ti\udcff"',1).encode('utf-8','surrogateescape'))
# sidecar: imported weights whose cache is broken
def imported(p):
    p['weights']['source']='imported'; p['weights']['cache']='imported_bad_sidecar.zoo.weights'; p['weights']['cache_checksum']='0123456789abcdef'
proj('zoo/imported_bad_sidecar.zoo',imported,'imported_bad_sidecar.zoo')
w('zoo/imported_bad_sidecar.zoo.weights',b'ZOOW'+bytes(40),'project','imported_bad_sidecar.zoo','weights')
def imported_missing(p):
    p['weights']['source']='imported'; p['weights']['cache']='nowhere.zoo.weights'; p['weights']['cache_checksum']='0123456789abcdef'
proj('zoo/imported_missing_sidecar.zoo',imported_missing,'imported_missing_sidecar.zoo')
def damaged(p):
    p['weights']['cache']='damaged_cache.zoo.weights'; p['weights']['cache_checksum']='0123456789abcdef'
proj('zoo/damaged_cache.zoo',damaged,'not a ZooWorld weights cache (wrong magic)')
w('zoo/damaged_cache.zoo.weights',bytes(100),'project','not valid JSON','weights')

# ---------------- CLI options ({B}: base folder, {T}: scratch)
def cli(args, expect): M.append((args,'cli','*',expect))
cli('export {B}/tube.zoo --frames -2147483648:2147483647 -o {T}/a.glb','--frames')
cli('export {B}/tube.zoo --frames 0:1000000000 -o {T}/a.glb','--frames')
cli('export {B}/tube.zoo --frames abc -o {T}/a.glb','--frames')
cli('export {B}/tube.zoo --frames 5:2 -o {T}/a.glb','--frames')
cli('export {B}/tube.zoo --fps 0 -o {T}/a.glb','--fps')
cli('export {B}/tube.zoo --fps nan -o {T}/a.glb','--fps')
cli('export {B}/tube.zoo -o {T}/a.xyz','a.xyz')
cli('export {B}/tube.zoo -o {T}/nofolder/a.glb','a.glb')
cli('pose {B}/tube.zoo --frame 1000000000 -o {T}/p.obj','--frame')
cli('pose {B}/tube.zoo --frame -2147483649 -o {T}/p.obj','--frame')
cli('pose {B}/tube.zoo --frame x -o {T}/p.obj','--frame')
cli('pose {B}/tube.zoo --target "tip=1,2" -o {T}/p.obj','--target')
cli('pose {B}/tube.zoo --target "nobody=1,2,3" -o {T}/p.obj','nobody')
cli('pose {B}/tube.zoo --target "tip=nan,0,0" -o {T}/p.obj','--target')
cli('pose {B}/tube.zoo --fix nobody -o {T}/p.obj','nobody')
cli('pose {B}/tube.zoo --iterations -5 -o {T}/p.obj','--iterations')
# handle targets no float32 file holds (once written with exit 0): named with the joint and the option
cli('pose {B}/tube.zoo --target "tip=1e300,0,0" -o {T}/p.obj',"tube.zoo: the pose: joint 'tip' (--target tip=1e300,0,0) reaches 1e+300 m, beyond")
cli('pose {B}/tube.zoo --target "tip=0,2e15,0" -o {T}/p.obj',"tube.zoo: the pose: joint 'tip' (--target tip=0,2e15,0) reaches 2e+15 m")
cli('pose {B}/tube.zoo --target "tip=1e300,0,0" --refine 2 -o {T}/p.ply',"p.ply not written")
# every exporter of posed surfaces refuses the 1e300 key like glTF (mesh sequences, point cache, FBX)
for o in ('seq.obj','seq.ply','a.pc2','a.fbx','a.gltf'):
    cli('export {B}/../zoo/anim_key_1e300.zoo -o {T}/'+o,"anim_key_1e300.zoo: export scene: frame 1, bone 'tip' reaches")
cli('deform {B}/tube.off --constraints {B}/tube.constraints --iterations 99999999999 -o {T}/d.off','--iterations')
cli('deform {B}/tube.off --constraints {B}/tube.constraints --tolerance nan -o {T}/d.off','--tolerance')
cli('deform {B}/tube.off --constraints {B}/tube.constraints --energy foo -o {T}/d.off','--energy')
cli('rig {B}/tube.off --skeleton {B}/tube.txt --delta nan -o {T}/r.zoo','--delta')
cli('rig {B}/tube.off --skeleton {B}/tube.txt --influences 100 -o {T}/r.zoo','--influences')
cli('rig {B}/tube.off --skeleton {B}/tube.txt -o {T}','is a folder')
cli('pseudo {B}/tube.txt --delta -1 -o {T}/p.off','--delta')
cli('weights {B}/tube.zoo --import {B}/tube.txt --influences 0','--influences')
cli('info {B}/tube.off --bogus','--bogus')
cli('info','argument')
cli('export {B}/tube.zoo -o','-o')
cli('import {B}/../assimp/garbage.fbx -o {T}/i.zoo','garbage.fbx: cannot read it')
cli('import {B}/../assimp/empty.gltf -o {T}/i.zoo','empty.gltf: empty file')
cli('import {B}/../assimp/huge_accessor.gltf -o {T}/i.zoo','huge_accessor.gltf: cannot read it')
cli('import {B}/../assimp/truncated.glb -o {T}/i.zoo','truncated.glb: cannot read it')
cli('import {B}/../assimp/no_triangles.gltf -o {T}/i.zoo','no_triangles.gltf: the file holds an incomplete scene')
cli('import {B}/../assimp/garbage.dae -o {T}/i.zoo','garbage.dae: cannot read it')
cli('import {B}/../assimp/missing_buffer.gltf -o {T}/i.zoo','missing_buffer.gltf')
cli('import {B}/tube.off -o {T}/i.zoo','not a rigged asset')
cli('import /dev/zero -o {T}/i.zoo','not a rigged asset')

open(os.path.join(root,'MANIFEST.tsv'),'w').write(
 "# The hostile-input corpus: one line per input and the outcome expected of every command that reads it\n"
 "# (tests/corpus/corpus_test.cpp). Fields, tab-separated:\n"
 "#   file      relative to this folder; gen/NAME: written by make_large.sh at test time; cli: the argument string\n"
 "#   reader    mesh skeleton constraints attachment project cli (which commands read it: see corpus_test.cpp)\n"
 "#   commands  * (every command of the reader) or a comma list of their names\n"
 "#   expect    ok (exit 0), or text the error message must contain after naming the file (exit 1)\n"
 + ''.join('\t'.join(x)+'\n' for x in M))
print(len(M))
G=[('gen/off_long_token.off','mesh','*',":4: vertex 1: 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx... (20000000 bytes)' is not a number"),
('gen/obj_long_line.obj','mesh','*',":2: vertex 1: 'yyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyy... (20000000 bytes)' is not a number"),
('gen/stl_long_token.stl','mesh','*',":4: facet 0 vertex 0: 'zzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzz... (20000000 bytes)' is not a number"),
('gen/skeleton_long_line.txt','skeleton','*',':1: garbage: expected a joint line'),
('gen/constraints_long_token.constraints','constraints','*',":1: coordinate 'nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn... (20000000 bytes)' is not a number"),
('gen/attachment_long_token.out','attachment','*',":1: weight 1 ('wwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwww... (20000000 bytes)') is not a number"),
('gen/skeleton_60k_numbers.txt','skeleton','*',':1: more than 256 fields on one line'),
('gen/pinocchio_60k_fields.out','skeleton','*',':1: more than 256 fields on one line'),
('gen/zoo_deep_nesting.zoo','project','*','nested more than'),
('gen/zoo_deep_objects.zoo','project','*','nested more than'),
('gen/zoo_long_string.zoo','project','*','a string longer than'),
('gen/folder.off','mesh','*','is a folder'),
('gen/folder.txt','skeleton','*','is a folder'),
('gen/fifo.off','mesh','*','is not a regular file'),
('gen/fifo.zoo','project','*','is not a regular file'),
('/dev/zero','mesh','info,rig,deform','is not a regular file'),
('/dev/zero','skeleton','*','is not a regular file'),
('/dev/zero','constraints','*','is not a regular file'),
('/dev/zero','attachment','*','is not a regular file'),
('/dev/zero','project','*','is not a regular file'),
]
open(os.path.join(root,'MANIFEST.tsv'),'a').write('# Written by make_large.sh at test time, and devices\n'+''.join('\t'.join(x)+'\n' for x in G))
