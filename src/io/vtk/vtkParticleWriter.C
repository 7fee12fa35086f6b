/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vtkParticleWriter.H"
#include "foamVtkOutputOptions.H"
#include "foamVtkFormatter.H"
#include "foamVtkOutput.H"
#include "OSspecific.H"
#include "error.H"

#include <fstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using namespace Foam::slurry;

//- Bytes of the appended payload of an array of n tuples
uint64_t payLoad(const particleFieldBase& f, std::size_t n)
{
    return
        f.kind() == fieldKind::real
      ? vtk::sizeofData<float>(n*f.nComponents())
      : vtk::sizeofData<label>(n*f.nComponents());
}


//- Declare a field's DataArray (XML pass)
void declare(vtk::formatter& fmt, const particleFieldBase& f, std::size_t n)
{
    const uint64_t bytes = payLoad(f, n);
    if (f.kind() == fieldKind::integer)
    {
        fmt.beginDataArray<label>(f.name(), bytes);
    }
    else if (f.nComponents() == 3)
    {
        fmt.beginDataArray<float, 3>(f.name(), bytes);
    }
    else
    {
        fmt.beginDataArray<float>(f.name(), bytes);
    }
    fmt.endDataArray();
}


//- Write a field's values (appended pass)
void append(vtk::formatter& fmt, const particleFieldBase& f, std::size_t n)
{
    fmt.writeSize(payLoad(f, n));
    const std::size_t nValues = n*f.nComponents();
    if (f.kind() == fieldKind::integer)
    {
        const auto* v = static_cast<const std::int64_t*>(f.data());
        for (std::size_t i = 0; i < nValues; ++i)
        {
            fmt.write(label(v[i]));
        }
    }
    else
    {
        const auto* v = static_cast<const double*>(f.data());
        for (std::size_t i = 0; i < nValues; ++i)
        {
            fmt.write(v[i]);
        }
    }
    fmt.flush();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::vtkParticleWriter::vtkParticleWriter
(
    const fileName& caseDir,
    const word& setName,
    const scalar startTime
)
:
    dir_(caseDir/"VTK"),
    setName_(setName),
    series_()
{
    series_.load(seriesFile(), true, startTime);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fileName Foam::slurry::vtkParticleWriter::seriesFile() const
{
    return dir_/(setName_ + ".vtp.series");
}


Foam::fileName Foam::slurry::vtkParticleWriter::write
(
    const particleSet& set,
    const scalar time,
    const label timeIndex
)
{
    const word file = setName_ + "_" + Foam::name(timeIndex) + ".vtp";
    writeFile
    (
        dir_/file,
        set,
        time,
        "set='" + setName_ + "' time='" + Foam::name(time)
      + "' index='" + Foam::name(timeIndex) + "'"
    );
    series_.append(time, file);
    series_.write(seriesFile());
    return dir_/file;
}


void Foam::slurry::vtkParticleWriter::writeFile
(
    const fileName& file,
    const particleSet& set,
    const scalar time,
    const std::string& comment
)
{
    mkDir(file.path());
    std::ofstream os(file, std::ios::binary);
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot open " << file << " for writing" << exit(FatalError);
    }

    autoPtr<vtk::formatter> fmtPtr =
        vtk::outputOptions(vtk::formatType::APPEND_BINARY).newFormatter(os);
    vtk::formatter& fmt = *fmtPtr;

    const std::size_t n = set.size();
    const particleFieldBase& position = set.get<vec3>("position");

    // Arrays in the order of the appended section
    std::vector<const particleFieldBase*> pointData;
    for (const auto& f : set.fields())
    {
        if (f->isOutput() && f->name() != "position")
        {
            pointData.push_back(f.get());
        }
    }

    // XML pass: structure and offsets
    fmt.xmlHeader().xmlComment(comment).beginVTKFile<vtk::fileTag::POLY_DATA>();

    const uint64_t timeBytes = vtk::sizeofData<float>(1);
    fmt.beginFieldData();
    fmt.beginDataArray<float, 1, 1>("TimeValue", timeBytes);
    fmt.endDataArray();
    fmt.endFieldData();

    fmt.tag
    (
        vtk::fileTag::PIECE,
        vtk::fileAttr::NUMBER_OF_POINTS, label(n),
        vtk::fileAttr::NUMBER_OF_VERTS, label(n)
    );

    fmt.tag(vtk::fileTag::POINTS);
    fmt.beginDataArray<float, 3>
    (
        vtk::dataArrayAttr::POINTS,
        payLoad(position, n)
    );
    fmt.endDataArray();
    fmt.endTag(vtk::fileTag::POINTS);

    const uint64_t labelBytes = vtk::sizeofData<label>(n);
    fmt.tag(vtk::fileTag::VERTS);
    fmt.beginDataArray<label>(vtk::dataArrayAttr::CONNECTIVITY, labelBytes);
    fmt.endDataArray();
    fmt.beginDataArray<label>(vtk::dataArrayAttr::OFFSETS, labelBytes);
    fmt.endDataArray();
    fmt.endTag(vtk::fileTag::VERTS);

    fmt.beginPointData();
    for (const particleFieldBase* f : pointData)
    {
        declare(fmt, *f, n);
    }
    fmt.endPointData();
    fmt.endPiece();
    fmt.endTag(vtk::fileTag::POLY_DATA);

    // Appended pass: the arrays, in declaration order
    fmt.beginAppendedData();

    fmt.writeSize(timeBytes);
    fmt.write(time);
    fmt.flush();

    append(fmt, position, n);

    fmt.writeSize(labelBytes);
    for (std::size_t i = 0; i < n; ++i)
    {
        fmt.write(label(i));
    }
    fmt.flush();
    fmt.writeSize(labelBytes);
    for (std::size_t i = 0; i < n; ++i)
    {
        fmt.write(label(i + 1));
    }
    fmt.flush();

    for (const particleFieldBase* f : pointData)
    {
        append(fmt, *f, n);
    }

    fmt.endAppendedData();
    fmt.endVTKFile();

    if (!os.good())
    {
        FatalErrorInFunction
            << "Error writing " << file << exit(FatalError);
    }
}


// ************************************************************************* //
