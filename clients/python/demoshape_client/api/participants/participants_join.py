from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error_out import ErrorOut
from ...models.join_in import JoinIn
from ...models.joined import Joined
from typing import cast



def _get_kwargs(
    slug: str,
    *,
    body: JoinIn,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}


    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/studies/{slug}/participants".format(slug=quote(str(slug), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorOut | Joined | None:
    if response.status_code == 200:
        response_200 = Joined.from_dict(response.json())



        return response_200

    if response.status_code == 201:
        response_201 = Joined.from_dict(response.json())



        return response_201

    if response.status_code == 400:
        response_400 = ErrorOut.from_dict(response.json())



        return response_400

    if response.status_code == 404:
        response_404 = ErrorOut.from_dict(response.json())



        return response_404

    if response.status_code == 409:
        response_409 = ErrorOut.from_dict(response.json())



        return response_409

    if response.status_code == 422:
        response_422 = ErrorOut.from_dict(response.json())



        return response_422

    if response.status_code == 429:
        response_429 = ErrorOut.from_dict(response.json())



        return response_429

    if response.status_code == 500:
        response_500 = ErrorOut.from_dict(response.json())



        return response_500

    if response.status_code == 503:
        response_503 = ErrorOut.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ErrorOut | Joined]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    slug: str,
    *,
    client: AuthenticatedClient | Client,
    body: JoinIn,

) -> Response[ErrorOut | Joined]:
    """ Join

     Consent given: the participant (one player row named by the panel id), their token and a play
    session.

    A panel id that joined before and is still playing resumes (200, a new token replaces the old one);
    one that
    completed, was screened out or withdrew gets 409. New participants need an open study with a free
    place.

    Args:
        slug (str): the study's slug
        body (JoinIn):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | Joined]
     """


    kwargs = _get_kwargs(
        slug=slug,
body=body,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    slug: str,
    *,
    client: AuthenticatedClient | Client,
    body: JoinIn,

) -> ErrorOut | Joined | None:
    """ Join

     Consent given: the participant (one player row named by the panel id), their token and a play
    session.

    A panel id that joined before and is still playing resumes (200, a new token replaces the old one);
    one that
    completed, was screened out or withdrew gets 409. New participants need an open study with a free
    place.

    Args:
        slug (str): the study's slug
        body (JoinIn):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | Joined
     """


    return sync_detailed(
        slug=slug,
client=client,
body=body,

    ).parsed

async def asyncio_detailed(
    slug: str,
    *,
    client: AuthenticatedClient | Client,
    body: JoinIn,

) -> Response[ErrorOut | Joined]:
    """ Join

     Consent given: the participant (one player row named by the panel id), their token and a play
    session.

    A panel id that joined before and is still playing resumes (200, a new token replaces the old one);
    one that
    completed, was screened out or withdrew gets 409. New participants need an open study with a free
    place.

    Args:
        slug (str): the study's slug
        body (JoinIn):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | Joined]
     """


    kwargs = _get_kwargs(
        slug=slug,
body=body,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    slug: str,
    *,
    client: AuthenticatedClient | Client,
    body: JoinIn,

) -> ErrorOut | Joined | None:
    """ Join

     Consent given: the participant (one player row named by the panel id), their token and a play
    session.

    A panel id that joined before and is still playing resumes (200, a new token replaces the old one);
    one that
    completed, was screened out or withdrew gets 409. New participants need an open study with a free
    place.

    Args:
        slug (str): the study's slug
        body (JoinIn):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | Joined
     """


    return (await asyncio_detailed(
        slug=slug,
client=client,
body=body,

    )).parsed
