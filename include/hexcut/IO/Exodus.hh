#pragma once
/// \file Exodus.hh
/// Exodus II reader and writer (.exo, .e): the reader on netCDF (ReadExodus.hh), the writer on
/// Debian's libexodusii (WriteExodus.hh). Built only when CMake finds the libraries (target
/// hexcut::exodus defines HEXCUT_WITH_EXODUS); without them both functions throw an IoError
/// saying so, so callers need no #ifdef.
///
/// Mapping (MeshData <-> Exodus):
///  - element blocks <-> the volume tags, cell array "gmsh:physical" (one block per tag, ids
///    ascending; no tags: one block 1), named by the dim-3 group names ("block_ID" otherwise);
///    the elements are written block by block, and the element id map keeps the input order,
///    which the reader restores;
///  - node sets, side sets (hex sides: MeshData's S1..S6 become Exodus's side numbers) and
///    element sets, with their names;
///  - point and cell data arrays <-> nodal and element variables at one time step (t = 0); a
///    k-component array becomes k variables NAME_0 .. NAME_k-1, read back as such.
///
///   hexcut::write_exodus("part.exo", mesh_data);
#include <hexcut/IO/ReadExodus.hh>
#include <hexcut/IO/WriteExodus.hh>
