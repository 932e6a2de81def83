import pytest

from tests.helpers.intrinsic_scene import annotation_doc
from train.evaluation import annotation_schema as sch


@pytest.mark.parametrize("mutate, field", [
    (lambda d: d.update(version=2), "version"),
    (lambda d: d.update(schema="other"), "schema"),
    (lambda d: d.pop("height"), "height"),
    (lambda d: d.update(width=0), "width"),
    (lambda d: d.update(source="crowd"), "source"),
    (lambda d: d.update(extra=1), "extra"),
    (lambda d: d["regions"][0].update(id="a"), "regions[0].id"),
    (lambda d: d["regions"][0].pop("polygons"), "regions[0]"),
    (lambda d: d["regions"][0]["polygons"][0].__delitem__(slice(2, None)), "regions[0].polygons[0]"),
    (lambda d: d["regions"][0].update(points=[[9, 1]]), "regions[0].points[0]"),
    (lambda d: d["regions"][0].update(mask_rle={"size": [6, 8], "counts": [5]}), "regions[0].mask_rle.counts"),
    (lambda d: d["regions"][0].update(mask_rle={"size": [8, 6], "counts": [48]}), "regions[0].mask_rle.size"),
    (lambda d: d["reflectance_edges"][0].update(width=0), "reflectance_edges[0].width"),
    (lambda d: d["canny"].update(high=1.0), "canny.high"),
    (lambda d: d["canny"].update(aperture=4), "canny.aperture"),
    (lambda d: d["canny"].update(l2gradient=1), "canny.l2gradient"),
])
def test_validator_names_file_and_field(mutate, field):
    d = annotation_doc()
    mutate(d)
    with pytest.raises(sch.AnnotationError) as e:
        sch.validate(d, "a.json")
    assert str(e.value).startswith(f"a.json: field '{field}'")




def test_valid_document_passes_and_non_objects_fail():
    sch.validate(annotation_doc(), "ok.json")
    with pytest.raises(sch.AnnotationError, match="l.json: an annotation must be a JSON object"):
        sch.validate([1], "l.json")
