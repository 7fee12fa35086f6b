/*---------------------------------------------------------------------------*\
  slurryFoam: coupled SPH-DEM for mineral slurries    | GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hdf5Checkpoint.H"
#include "OSspecific.H"
#include "error.H"
#include "atomicOutput.H"

#include <algorithm>
#include <stdexcept>

#include <hdf5.h>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const char* const Foam::slurry::hdf5Checkpoint::fileName_ = "particles.h5";

namespace
{

const char* const formatName = "slurryFoam particle checkpoint";

//- Version 2: datasets chunked with Fletcher-32 checksums, metadata in
//  HDF5's 1.8 format (checksummed object headers); version 1 (the same
//  layout, unchecksummed) is still read
const std::int64_t formatVersion = 2;
const std::int64_t oldestVersion = 1;

//- No HDF5 clean-up at exit: after a failed write (a full disk) the file
//  cannot be closed, and the library's exit handler would crash flushing
//  it after the error was reported.  Every successful write and read
//  closes its handles itself.  (Before any other HDF5 call: at load.)
const herr_t noExitCleanUp = H5dont_atexit();


// * * * * * * * * * * * * * * * Local Helpers * * * * * * * * * * * * * * //

//- Silence HDF5's own error printing: we report errors ourselves
struct quietHdf5
{
    H5E_auto2_t func;
    void* data;
    quietHdf5()
    {
        H5Eget_auto2(H5E_DEFAULT, &func, &data);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~quietHdf5()
    {
        H5Eset_auto2(H5E_DEFAULT, func, data);
    }
};


//- Closes an HDF5 handle on scope exit
struct handle
{
    hid_t id;
    herr_t (*close)(hid_t);
    handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
    ~handle() { if (id >= 0) close(id); }
    handle(const handle&) = delete;
    operator hid_t() const { return id; }
};


//- A write that failed (thrown inside the scope of the open handles)
struct writeFailure : std::runtime_error
{
    using std::runtime_error::runtime_error;
};


[[noreturn]] void fail(const Foam::fileName& file, const std::string& what)
{
    FatalErrorInFunction
        << "Checkpoint file " << file << ": " << what.c_str() << Foam::nl
        << Foam::exit(Foam::FatalError);
    std::abort();
}


template<class T> hid_t memType();
template<> hid_t memType<double>() { return H5T_NATIVE_DOUBLE; }
template<> hid_t memType<std::int64_t>() { return H5T_NATIVE_INT64; }


template<class T>
void writeAttr(hid_t obj, const char* name, const T& value)
{
    handle space(H5Screate(H5S_SCALAR), H5Sclose);
    handle attr
    (
        H5Acreate2(obj, name, memType<T>(), space, H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose
    );
    H5Awrite(attr, memType<T>(), &value);
}


void writeStringAttr(hid_t obj, const char* name, const std::string& value)
{
    handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, value.size() + 1);
    handle space(H5Screate(H5S_SCALAR), H5Sclose);
    handle attr
    (
        H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose
    );
    H5Awrite(attr, type, value.c_str());
}


template<class T>
bool readAttr(hid_t obj, const char* name, T& value)
{
    if (H5Aexists(obj, name) <= 0)
    {
        return false;
    }
    handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    return attr >= 0 && H5Aread(attr, memType<T>(), &value) >= 0;
}


bool readStringAttr(hid_t obj, const char* name, std::string& value)
{
    if (H5Aexists(obj, name) <= 0)
    {
        return false;
    }
    handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    handle type(H5Aget_type(attr), H5Tclose);
    const std::size_t n = H5Tget_size(type);
    std::string buf(n, '\0');
    handle memtype(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memtype, n);
    if (H5Aread(attr, memtype, buf.data()) < 0)
    {
        return false;
    }
    value = buf.c_str();
    return true;
}


//- Names of the links (groups, datasets) below obj, in creation order
//  when tracked, else by name
std::vector<std::string> children(hid_t obj)
{
    std::vector<std::string> names;
    H5Literate
    (
        obj, H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t, const char* name, const H5L_info_t*, void* op) -> herr_t
        {
            static_cast<std::vector<std::string>*>(op)->push_back(name);
            return 0;
        },
        &names
    );
    return names;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::hdf5Checkpoint::write
(
    const fileName& file,
    const std::vector<const particleSet*>& sets,
    const runState& state
)
{
    quietHdf5 quiet;
    mkDir(file.path());
    const fileName tmp(atomicOutput::temporary(file));

    // A failure (a full disk) leaves the scope first, so that every HDF5
    // handle is closed before the run stops, and removes the temporary
    std::string failure;
    try
    {
        handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_LATEST);
        H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
        handle f
        (
            H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl),
            H5Fclose
        );
        if (f < 0)
        {
            throw writeFailure("cannot create the file");
        }

        writeStringAttr(f, "format", formatName);
        writeAttr(f, "version", formatVersion);
        writeAttr(f, "time", state.time);
        writeAttr(f, "timeIndex", state.timeIndex);
        writeAttr(f, "deltaT", state.deltaT);
        writeAttr(f, "deltaT0", state.deltaT0);

        {
            handle g
            (
                H5Gcreate2(f, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                H5Gclose
            );
            for (const auto& kv : state.values)
            {
                writeAttr(g, kv.first.c_str(), kv.second);
            }
        }

        for (const particleSet* set : sets)
        {
            handle g
            (
                H5Gcreate2
                (
                    f, set->name().c_str(),
                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT
                ),
                H5Gclose
            );
            if (g < 0)
            {
                throw writeFailure("cannot create group '" + set->name() + "'");
            }
            writeAttr(g, "size", std::int64_t(set->size()));

            for (const auto& field : set->fields())
            {
                if (!field->isRestart())
                {
                    continue;
                }
                const int rank = field->nComponents() == 1 ? 1 : 2;
                const hsize_t dims[2] =
                {
                    hsize_t(set->size()),
                    hsize_t(field->nComponents())
                };
                const hid_t type =
                    field->kind() == fieldKind::real
                  ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;

                handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);

                // Chunks of up to 64 k rows, each with a Fletcher-32
                // checksum that a read verifies
                handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
                if (set->size())
                {
                    const hsize_t chunk[2] =
                    {
                        std::min(dims[0], hsize_t(65536)), dims[1]
                    };
                    H5Pset_chunk(dcpl, rank, chunk);
                    H5Pset_fletcher32(dcpl);
                }
                handle d
                (
                    H5Dcreate2
                    (
                        g, field->name().c_str(), type, space,
                        H5P_DEFAULT, dcpl, H5P_DEFAULT
                    ),
                    H5Dclose
                );
                if
                (
                    d < 0
                 || (
                        set->size()
                     && H5Dwrite
                        (
                            d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                            field->data()
                        ) < 0
                    )
                )
                {
                    throw writeFailure
                    (
                        "cannot write field '" + field->name()
                      + "' of set '" + set->name() + "'"
                    );
                }
                writeAttr(d, "flags", std::int64_t(field->flags()));
            }
        }
        if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0)
        {
            throw writeFailure("cannot flush the file");
        }
    }
    catch (const writeFailure& e)
    {
        failure = e.what();
    }
    if (!failure.empty())
    {
        Foam::rm(tmp);
        fail(tmp, failure + " (disk full?)");
    }

    if (!Foam::mv(tmp, file))
    {
        fail(file, "cannot rename " + tmp + " to it");
    }
}


Foam::slurry::hdf5Checkpoint::runState Foam::slurry::hdf5Checkpoint::read
(
    const fileName& file,
    const std::vector<particleSet*>& sets,
    std::vector<setReport>& reports,
    const std::vector<bool>& optional
)
{
    quietHdf5 quiet;

    if (!isFile(file))
    {
        fail(file, "no such file");
    }
    if (H5Fis_hdf5(file.c_str()) <= 0)
    {
        fail(file, "not an HDF5 file (corrupt or truncated?)");
    }
    // Closing the file closes whatever a failed read left open
    handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl), H5Fclose);
    if (f < 0)
    {
        fail(file, "cannot be opened as HDF5 (corrupt or truncated?)");
    }

    std::string format;
    std::int64_t version = 0;
    if (!readStringAttr(f, "format", format) || format != formatName)
    {
        fail(file, "not a slurryFoam checkpoint (no 'format' attribute)");
    }
    if
    (
        !readAttr(f, "version", version)
     || version < oldestVersion || version > formatVersion
    )
    {
        fail
        (
            file,
            "checkpoint version " + std::to_string(version)
          + ", this build reads versions " + std::to_string(oldestVersion)
          + " to " + std::to_string(formatVersion)
        );
    }

    runState state;
    if
    (
        !readAttr(f, "time", state.time)
     || !readAttr(f, "timeIndex", state.timeIndex)
     || !readAttr(f, "deltaT", state.deltaT)
     || !readAttr(f, "deltaT0", state.deltaT0)
    )
    {
        fail(file, "the run state (time, timeIndex, deltaT) is incomplete");
    }

    if (H5Lexists(f, "state", H5P_DEFAULT) > 0)
    {
        handle g(H5Gopen2(f, "state", H5P_DEFAULT), H5Gclose);
        const int nAttr = H5Aget_num_attrs(g);
        for (int a = 0; a < nAttr; ++a)
        {
            handle attr(H5Aopen_by_idx
            (
                g, ".", H5_INDEX_NAME, H5_ITER_INC, hsize_t(a),
                H5P_DEFAULT, H5P_DEFAULT
            ), H5Aclose);
            char name[256];
            H5Aget_name(attr, sizeof(name), name);
            double v = 0;
            if (H5Aread(attr, H5T_NATIVE_DOUBLE, &v) < 0)
            {
                fail(file, std::string("cannot read state value ") + name);
            }
            state.values[name] = v;
        }
    }

    reports.assign(sets.size(), setReport());

    for (std::size_t s = 0; s < sets.size(); ++s)
    {
        particleSet& set = *sets[s];
        const std::string& setName = set.name();

        if (H5Lexists(f, setName.c_str(), H5P_DEFAULT) <= 0)
        {
            if (s < optional.size() && optional[s])
            {
                set.resize(0);
                reports[s].absent = true;
                continue;
            }
            std::string held;
            for (const std::string& nm : children(f))
            {
                if (nm != "state")
                {
                    held += (held.empty() ? "" : " ") + nm;
                }
            }
            fail
            (
                file,
                "has no particle set '" + setName + "' (a set of"
                " constant/sphDemProperties); it holds the sets: " + held
            );
        }
        handle g(H5Gopen2(f, setName.c_str(), H5P_DEFAULT), H5Gclose);
        std::int64_t n = -1;
        if (g < 0 || !readAttr(g, "size", n) || n < 0)
        {
            fail(file, "set '" + setName + "' has no valid size");
        }
        set.resize(std::size_t(n));

        std::vector<std::string> inFile = children(g);
        for (const std::string& fieldName : inFile)
        {
            handle d(H5Dopen2(g, fieldName.c_str(), H5P_DEFAULT), H5Dclose);
            if (d < 0)
            {
                fail(file, "cannot open dataset " + setName + "/" + fieldName);
            }
            handle space(H5Dget_space(d), H5Sclose);
            handle type(H5Dget_type(d), H5Tclose);
            const int rank = H5Sget_simple_extent_ndims(space);
            hsize_t dims[2] = {0, 1};
            if (rank < 1 || rank > 2)
            {
                fail(file, "dataset " + setName + "/" + fieldName + " has rank "
                    + std::to_string(rank));
            }
            H5Sget_simple_extent_dims(space, dims, nullptr);
            const int nComp = rank == 1 ? 1 : int(dims[1]);
            if (std::int64_t(dims[0]) != n)
            {
                fail
                (
                    file,
                    "dataset " + setName + "/" + fieldName + " holds "
                  + std::to_string(dims[0]) + " values for "
                  + std::to_string(n) + " particles"
                );
            }
            const fieldKind kind =
                H5Tget_class(type) == H5T_INTEGER
              ? fieldKind::integer : fieldKind::real;

            std::int64_t flags = outputAndRestart;
            readAttr(d, "flags", flags);

            particleFieldBase* field = nullptr;
            try
            {
                field = &set.add(fieldName, kind, nComp, unsigned(flags));
            }
            catch (const std::exception& e)
            {
                fail(file, e.what());
            }
            if (field->kind() != kind || field->nComponents() != nComp)
            {
                fail
                (
                    file,
                    "dataset " + setName + "/" + fieldName + " has "
                  + std::to_string(nComp) + " components, the solver's "
                  + field->typeName() + " field has "
                  + std::to_string(field->nComponents())
                );
            }
            const hid_t mem =
                kind == fieldKind::real ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
            if
            (
                n > 0
             && H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, field->data()) < 0
            )
            {
                fail
                (
                    file,
                    "cannot read dataset " + setName + "/" + fieldName
                  + " (its checksum does not match, or the file is"
                    " truncated: the file is corrupt)"
                );
            }
        }

        for (const auto& field : set.fields())
        {
            if (!field->isRestart())
            {
                continue;
            }
            bool found = false;
            for (const std::string& nm : inFile)
            {
                found = found || nm == field->name();
            }
            if (!found)
            {
                reports[s].missing.push_back(field->name());
            }
        }
    }

    return state;
}


std::vector<std::string> Foam::slurry::hdf5Checkpoint::setNames
(
    const fileName& file
)
{
    quietHdf5 quiet;
    handle f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (f < 0)
    {
        fail(file, "cannot be opened as HDF5 (corrupt or truncated?)");
    }
    std::vector<std::string> names;
    for (const std::string& nm : children(f))
    {
        if (nm != "state")
        {
            names.push_back(nm);
        }
    }
    return names;
}


// ************************************************************************* //
