/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vtkParticleWriter.H"
#include "foamVtkOutputOptions.H"
#include "foamVtkFormatter.H"
#include "foamVtkOutput.H"
#include "OSspecific.H"
#include "error.H"
#include "OFstream.H"
#include "atomicOutput.H"

#include <cstdlib>
#include <sstream>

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
    const label startIndex
)
:
    dir_(caseDir/"VTK"),
    setName_(setName),
    series_()
{
    atomicOutput::removeStale(dir_);

    // <setName>_<index>.vtp, index < startIndex
    const std::string stem = setName_ + "_";
    for (const fileName& f : readDir(dir_, fileName::FILE))
    {
        const std::string& s = f;
        if
        (
            s.size() <= stem.size() + 4
         || s.compare(0, stem.size(), stem) != 0
         || s.compare(s.size() - 4, 4, ".vtp") != 0
        )
        {
            continue;
        }
        const std::string digits =
            s.substr(stem.size(), s.size() - stem.size() - 4);
        if (digits.find_first_not_of("0123456789") != std::string::npos)
        {
            continue;
        }
        scalar time = 0;
        if (std::stoll(digits) < startIndex && readTime(dir_/f, time))
        {
            series_.append(time, f);
        }
    }
    series_.sort();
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
    std::ostringstream timeText;
    timeText.precision(15);
    timeText << time;
    writeFile
    (
        dir_/file,
        set,
        time,
        "set='" + setName_ + "' time='" + timeText.str()
      + "' index='" + Foam::name(timeIndex) + "'"
    );
    series_.append(time, file);

    const fileName tmp = atomicOutput::temporary(seriesFile());
    {
        OFstream os(tmp);
        series_.print(os);
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << tmp << " (disk full?)" << nl
                << exit(FatalError);
        }
    }
    atomicOutput::commit(tmp, seriesFile());
    return dir_/file;
}


bool Foam::slurry::vtkParticleWriter::readTime
(
    const fileName& file,
    scalar& time
)
{
    std::ifstream is(file, std::ios::binary);
    std::string header(1024, '\0');
    is.read(&header[0], header.size());
    header.resize(is.gcount());
    const std::size_t at = header.find("time='");
    if (at == std::string::npos)
    {
        return false;
    }
    char* end = nullptr;
    const char* begin = header.c_str() + at + 6;
    time = std::strtod(begin, &end);
    return end != begin && *end == '\'';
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
    const fileName tmp = atomicOutput::temporary(file);
    std::ofstream os(tmp, std::ios::binary);
    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot open " << tmp << " for writing" << exit(FatalError);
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

    os.close();
    if (!os.good())
    {
        FatalErrorInFunction
            << "Error writing " << tmp << " (disk full?)" << exit(FatalError);
    }
    atomicOutput::commit(tmp, file);
}


// ************************************************************************* //
